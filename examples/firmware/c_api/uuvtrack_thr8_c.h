/* C-callable facade over one statically allocated 8-thruster controller (the float EDLISMC
 * of the BlueROV2 Heavy: ThrusterController<ThrusterIsmc<float, 8>, 8, 14> with the
 * per-thruster gate and direction-preserving scaling of its setup, src/heavy_controller.hpp).
 * It returns the thrust command of each thruster and whether it was sent at this step: what
 * goes on the bus to the thruster controllers. No heap, no exceptions; not reentrant (one
 * controller per program, called from one context).
 *
 * Units: SI; eta, nu and the reference as in uuvtrack_c.h (whose uuvtrack_reference and
 * uuvtrack_result this header uses); thrusts u [N] per thruster, positive along the
 * thruster's direction (uuvtrack::bluerov2HeavyThrusters: 1-4 horizontal, 5-8 vertical).
 * One call of uuvtrack_thr8_step() per control period, at strictly increasing times t [s];
 * each thruster holds its latest command until the next one is sent. */
#ifndef UUVTRACK_THR8_C_H
#define UUVTRACK_THR8_C_H

#include <stdint.h>

#include "uuvtrack_c.h"

#ifdef __cplusplus
extern "C" {
#endif

#define UUVTRACK_THR8_N 8

/* What a caller may set; uuvtrack_thr8_default_config() fills the values of
 * scenarios/bluerov2_helix.yaml (src/heavy_controller.hpp, docs/firmware.md). Everything
 * else is fixed: the Heavy's model, geometry and T200 limits (compile-time presets) and the
 * scenario's trigger policy (filtered: each thruster's command low-passed with a 0.034 s
 * time constant before the gate, the filtered value sent; no minimum interval). */
typedef struct uuvtrack_thr8_config {
  float period;             /* control period T [s], (0, 10] */
  float tau_max;            /* the law's bound on each generalised force [N, N m] */
  float location_alpha1[6]; /* location loop surface slopes [-], > 0 */
  float location_alpha2[6]; /* location loop integral weights [1/s], >= 0 */
  float location_eps[6];    /* location loop reaching rates [1/s], >= 0 */
  float speed_alpha1[6];    /* speed loop surface slopes [-], > 0 */
  float speed_alpha2[6];    /* speed loop integral weights [1/s], >= 0 */
  float speed_eps[6];       /* speed loop reaching rates [1/s], >= 0 */
  float sigma;              /* per-thruster relative trigger threshold [-], [0, 1) */
  float xi;                 /* per-thruster absolute trigger threshold [N], >= 0 */
  uint8_t event_triggered;  /* 1: EDLISMC (per-thruster gate); 0: every thruster
                               gets its command at every step (DLISMC) */
} uuvtrack_thr8_config;

/* What the latest uuvtrack_thr8_step() did. */
typedef struct uuvtrack_thr8_status {
  float u_computed[UUVTRACK_THR8_N];       /* allocation of the law's force [N] */
  float u_sent[UUVTRACK_THR8_N];           /* what the thrusters hold [N] */
  float tau_computed[6];                   /* the law's achieved force B u_computed [N, N m] */
  float tau_sent[6];                       /* B u_sent [N, N m] */
  float nu_d[6];                           /* virtual velocity [m/s, rad/s] */
  uint32_t command_count[UUVTRACK_THR8_N]; /* commands sent per thruster since init/reset */
  uint8_t sent[UUVTRACK_THR8_N];           /* 1: thruster got a new command at this step */
  uint8_t saturated[UUVTRACK_THR8_N];      /* 1: u_computed at its forward/reverse limit */
  uint8_t input_rejected;                  /* 1: this step's input was rejected, u held */
  uint32_t rejected_samples;               /* rejected steps since init/reset */
} uuvtrack_thr8_status;

/* Fills *cfg with the configuration of scenarios/bluerov2_helix.yaml. */
void uuvtrack_thr8_default_config(uuvtrack_thr8_config* cfg);

/* Validates cfg (NULL: the defaults) and builds the controller. UUVTRACK_ERR_PARAMETERS when
 * a field is out of range: uuvtrack_thr8_last_error() names it (e.g. "thrusters.sigma",
 * "controller.ismc.speed.eps"); the previous controller, if any, is kept. */
int uuvtrack_thr8_init(const uuvtrack_thr8_config* cfg);

/* The next step is a first sample again (integrators, gate and counters cleared). */
int uuvtrack_thr8_reset(void);

/* One control period: measured eta, nu and the reference at time t [s]. Writes the held
 * thrust of every thruster to u_out [N] and 1/0 to sent_out (a new command this step);
 * either may be NULL. Returns UUVTRACK_OK, UUVTRACK_REJECTED (input not finite or t not
 * increasing: u held, nothing sent) or an error. */
int uuvtrack_thr8_step(float t, const float eta[6], const float nu[6],
                       const uuvtrack_reference* ref, float u_out[UUVTRACK_THR8_N],
                       uint8_t sent_out[UUVTRACK_THR8_N]);

/* Copies the status of the latest step. */
int uuvtrack_thr8_get_status(uuvtrack_thr8_status* out);

/* The field named by the latest UUVTRACK_ERR_PARAMETERS ("" when none); a static string. */
const char* uuvtrack_thr8_last_error(void);

#ifdef __cplusplus
}
#endif

#endif
