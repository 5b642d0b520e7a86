/* A small C program using the 8-thruster C facade (uuvtrack_thr8_c.h): checks the contract
 * of default_config / init / step / status / reset and runs a short closed loop. Built for
 * the Cortex-M4F and the host like the C++ examples; prints
 *   C ok <what> | C FAIL <what>    one line per check
 *   C u <8 values>                 the first thrust command (compared host vs QEMU)
 *   C loop <8 command counts>      after the closed loop
 *   C eta <6 values>               its final pose
 * and exits non-zero when a check fails. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "platform.h"
#include "trace.h"
#include "uuvtrack_thr8_c.h"

#define NT UUVTRACK_THR8_N

static int g_failures = 0;
static fw_line g_line;

static void check(int ok, const char* what) {
  fw_line_str(&g_line, ok ? "C ok " : "C FAIL ");
  fw_line_str(&g_line, what);
  fw_line_flush(&g_line);
  if (!ok) ++g_failures;
}

static void printv(const char* tag, const float* v, int n) {
  fw_line_str(&g_line, tag);
  for (int i = 0; i < n; ++i) {
    fw_line_char(&g_line, ' ');
    fw_line_fixed(&g_line, v[i], 4);
  }
  fw_line_flush(&g_line);
}

/* The BlueROV2 Heavy's thrust configuration matrix as published (rows X Y Z K M N; the
 * `tcm` of blue_description, include/uuvtrack/dynamics/presets/bluerov2_heavy.hpp). */
static const float kTcm[6][NT] = {
    {-0.707f, -0.707f, 0.707f, 0.707f, 0.0f, 0.0f, 0.0f, 0.0f},
    {0.707f, -0.707f, 0.707f, -0.707f, 0.0f, 0.0f, 0.0f, 0.0f},
    {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f},
    {0.0f, 0.0f, 0.0f, 0.0f, -0.21805f, 0.21805f, -0.21805f, 0.21805f},
    {0.0f, 0.0f, 0.0f, 0.0f, -0.12f, -0.12f, 0.12f, 0.12f},
    {0.1888f, -0.1888f, -0.1888f, 0.1888f, 0.0f, 0.0f, 0.0f, 0.0f}};
static const float kForward = 51.4849125f; /* T200 at 16 V, 5.25 kgf [N] */
static const float kReverse = 39.9130655f; /* 4.07 kgf [N] */
/* The default trigger policy's low-pass time constant [s] (filtered, as in
 * scenarios/bluerov2_helix.yaml). */
static const float kFilter = 0.034f;

static void force(const float u[NT], float tau[6]) {
  for (int j = 0; j < 6; ++j) {
    tau[j] = 0.0f;
    for (int i = 0; i < NT; ++i) tau[j] += kTcm[j][i] * u[i];
  }
}

static int within_limits(const float u[NT]) {
  for (int i = 0; i < NT; ++i)
    if (!isfinite(u[i]) || u[i] > kForward * 1.0001f || u[i] < -kReverse * 1.0001f) return 0;
  return 1;
}

static void hold_at(uuvtrack_reference* r, const float pose[6]) {
  for (int i = 0; i < 6; ++i) {
    r->eta_d[i] = pose[i];
    r->eta_d_dot[i] = 0.0f;
    r->eta_d_ddot[i] = 0.0f;
  }
}

int main(void) {
  fw_line_clear(&g_line);
  const float hold[6] = {0.5f, 0.3f, 0.4f, 0.0f, 0.0f, 0.0f};
  float eta[6] = {0.0f, 0.0f, 0.0f, 0.05f, 0.0f, 0.05f};
  float nu[6] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  float u[NT], u_prev[NT];
  uint8_t sent[NT];
  uuvtrack_reference ref;
  uuvtrack_thr8_status st;
  uuvtrack_thr8_config cfg;
  hold_at(&ref, hold);

  check(uuvtrack_thr8_step(0.0f, eta, nu, &ref, u, sent) == UUVTRACK_ERR_NOT_INITIALISED,
        "step before init is refused");
  check(uuvtrack_thr8_get_status(&st) == UUVTRACK_ERR_NOT_INITIALISED,
        "status before init is refused");

  /* Validation names the field. */
  uuvtrack_thr8_default_config(&cfg);
  check(cfg.sigma == 0.02f && cfg.xi == 0.731f && cfg.speed_alpha2[3] == 4.256f &&
            cfg.event_triggered == 1u && cfg.period == 0.1f,
        "default config: bluerov2_helix.yaml's, T = 0.1 s");
  cfg.sigma = 1.5f;
  check(uuvtrack_thr8_init(&cfg) == UUVTRACK_ERR_PARAMETERS &&
            strcmp(uuvtrack_thr8_last_error(), "thrusters.sigma") == 0,
        "sigma = 1.5 is refused, naming thrusters.sigma");
  uuvtrack_thr8_default_config(&cfg);
  cfg.speed_eps[2] = -1.0f;
  check(uuvtrack_thr8_init(&cfg) == UUVTRACK_ERR_PARAMETERS &&
            strcmp(uuvtrack_thr8_last_error(), "controller.ismc.speed.eps") == 0,
        "a negative speed eps is refused, naming controller.ismc.speed.eps");
  check(uuvtrack_thr8_step(0.0f, eta, nu, &ref, u, sent) == UUVTRACK_ERR_NOT_INITIALISED,
        "no controller after a refused init");
  check(uuvtrack_thr8_init(0) == UUVTRACK_OK && uuvtrack_thr8_last_error()[0] == '\0',
        "init with the defaults");
  check(uuvtrack_thr8_step(0.0f, eta, 0, &ref, u, sent) == UUVTRACK_ERR_ARGUMENT,
        "null nu is refused");

  /* First sample: every thruster gets its command, within the T200 limits, and the status's
   * tau_sent is the published B times it. */
  check(uuvtrack_thr8_step(0.0f, eta, nu, &ref, u, sent) == UUVTRACK_OK, "first step");
  check(uuvtrack_thr8_get_status(&st) == UUVTRACK_OK, "status");
  int all = 1;
  for (int i = 0; i < NT; ++i)
    all &= sent[i] == 1u && st.sent[i] == 1u && st.command_count[i] == 1u && st.u_sent[i] == u[i];
  check(all, "first sample sends every thruster once, u_out is u_sent");
  check(within_limits(u), "first command finite and within the T200 limits");
  float tau[6];
  force(u, tau);
  int b_ok = 1;
  for (int j = 0; j < 6; ++j)
    b_ok &= fabsf(tau[j] - st.tau_sent[j]) <= 2e-3f * (1.0f + fabsf(tau[j]));
  check(b_ok, "tau_sent = published tcm x u_sent (to the tcm's printed precision)");
  printv("C u", u, NT);

  /* Second sample: held thrusters keep their command bit for bit, sent ones take the
   * low-passed allocation of the filtered policy, bit for bit too (time constant kFilter,
   * T = 0.1 s; the filter starts at the first sample's command, which every thruster was
   * sent; the library's expression in the same order, no FMA). */
  for (int i = 0; i < NT; ++i) u_prev[i] = u[i];
  check(uuvtrack_thr8_step(0.1f, eta, nu, &ref, u, sent) == UUVTRACK_OK, "second step");
  uuvtrack_thr8_get_status(&st);
  int held_ok = 1;
  for (int i = 0; i < NT; ++i)
    held_ok &=
        u[i] == (sent[i] ? u_prev[i] + 0.1f / (kFilter + 0.1f) * (st.u_computed[i] - u_prev[i])
                         : u_prev[i]);
  check(held_ok, "gate: held thrusters keep u(t_k), sent ones the filtered allocation");

  /* A non-finite measurement is rejected: nothing sent, u held. */
  for (int i = 0; i < NT; ++i) u_prev[i] = u[i];
  eta[0] = NAN;
  check(uuvtrack_thr8_step(0.2f, eta, nu, &ref, u, sent) == UUVTRACK_REJECTED,
        "NaN eta is rejected");
  eta[0] = 0.0f;
  uuvtrack_thr8_get_status(&st);
  int same = 1;
  for (int i = 0; i < NT; ++i) same &= u[i] == u_prev[i] && sent[i] == 0u;
  check(same && st.input_rejected && st.rejected_samples == 1u,
        "output held, nothing sent, rejection counted");

  /* reset(): counters cleared, the next step is a first sample. */
  check(uuvtrack_thr8_reset() == UUVTRACK_OK, "reset");
  check(uuvtrack_thr8_step(0.0f, eta, nu, &ref, u, sent) == UUVTRACK_OK, "first step after reset");
  uuvtrack_thr8_get_status(&st);
  all = 1;
  for (int i = 0; i < NT; ++i) all &= st.command_count[i] == 1u;
  check(all && st.rejected_samples == 0u, "counters restart after reset");

  /* A short closed loop: hold [0.5, 0.3, 0.4, 0, 0, 0] for 10 s from [0, 0, 0, 0.05, 0, 0.05]
   * on a simplified Heavy: diagonal rigid-body plus added mass, linear plus quadratic damping
   * (the preset's numbers), 2 N net weight, no Coriolis, eta_dot = nu (small angles), force =
   * published tcm x u. The error must shrink, the thrusts stay within the limits and the gate
   * must save at least half of the commands. */
  const float mass[6] = {19.0f, 26.2f, 28.1f, 0.28f, 0.28f, 0.28f};
  const float damp_lin[6] = {4.03f, 6.22f, 5.18f, 0.07f, 0.07f, 0.07f};
  const float damp_quad[6] = {18.18f, 21.66f, 36.99f, 1.55f, 1.55f, 1.55f};
  const float net_weight = 114.8f - 112.8f; /* [N], down (+z) */
  float e0 = 0.0f;
  for (int i = 0; i < 6; ++i) e0 += fabsf(eta[i] - hold[i]);
  check(uuvtrack_thr8_reset() == UUVTRACK_OK &&
            uuvtrack_thr8_step(0.0f, eta, nu, &ref, u, sent) == UUVTRACK_OK,
        "hold: first step");
  int bounded = within_limits(u);
  for (int k = 1; k <= 100; ++k) {
    force(u, tau);
    tau[2] += net_weight;
    for (int n = 0; n < 100; ++n) { /* 1 ms Euler substeps with u held */
      for (int i = 0; i < 6; ++i) {
        const float damping = (damp_quad[i] * fabsf(nu[i]) + damp_lin[i]) * nu[i];
        nu[i] += 0.001f * (tau[i] - damping) / mass[i];
        eta[i] += 0.001f * nu[i];
      }
    }
    if (uuvtrack_thr8_step(0.1f * (float)k, eta, nu, &ref, u, sent) != UUVTRACK_OK) bounded = 0;
    bounded &= within_limits(u);
  }
  uuvtrack_thr8_get_status(&st);
  uint32_t commands = 0;
  for (int i = 0; i < NT; ++i) commands += st.command_count[i];
  float e1 = 0.0f;
  for (int i = 0; i < 6; ++i) e1 += fabsf(eta[i] - hold[i]);
  check(bounded, "hold: every step accepted, thrusts within the limits");
  check(e1 < 0.2f * e0, "hold: the pose error shrinks by at least 5x in 10 s");
  check(commands >= (uint32_t)NT && commands < (uint32_t)NT * 101u / 2u,
        "hold: the gate saves at least half of the thruster samples");
  fw_line_str(&g_line, "C loop");
  for (int i = 0; i < NT; ++i) {
    fw_line_char(&g_line, ' ');
    fw_line_u32(&g_line, st.command_count[i]);
  }
  fw_line_flush(&g_line);
  printv("C eta", eta, 6);

  fw_line_str(&g_line, "C result failures=");
  fw_line_u32(&g_line, (uint32_t)g_failures);
  fw_line_flush(&g_line);
  return g_failures == 0 ? 0 : 1;
}
