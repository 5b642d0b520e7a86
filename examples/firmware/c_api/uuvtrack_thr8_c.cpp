// The C facade of uuvtrack_thr8_c.h: one fw::heavy::Controller in static storage, built by
// fw::heavy::build() (heavy_setup.cpp) from the caller's configuration after validation.
#include "uuvtrack_thr8_c.h"

#include <cstddef>

#include "heavy_controller.hpp"
#include "heavy_step.hpp"
#include "static_instance.hpp"

namespace {

using fw::heavy::Controller;
using Vec6 = uuvtrack::Vector6<float>;
constexpr int kN = fw::heavy::kThrusters;
static_assert(kN == UUVTRACK_THR8_N, "the facade's thruster count");

fw::StaticInstance<Controller> g_controller;
fw::StaticInstance<fw::heavy::Config> g_config;  // the configuration being validated / built
char g_error_field[uuvtrack::ValidationResult::kFieldCapacity];

Vec6 toVec6(const float x[6]) { return Eigen::Map<const Vec6>(x); }

void copy6(const Vec6& v, float out[6]) {
  for (int i = 0; i < 6; ++i) out[i] = v(i);
}

void set6(Vec6& v, const float in[6]) {
  for (int i = 0; i < 6; ++i) v(i) = in[i];
}

}  // namespace

extern "C" {

void uuvtrack_thr8_default_config(uuvtrack_thr8_config* cfg) {
  if (cfg == nullptr) return;
  const fw::heavy::Config& c = g_config.emplaceFrom(fw::heavy::defaultConfig);
  const uuvtrack::DualLoopIsmcParams<float>& g = c.controller.ismc;
  cfg->period = c.controller.period;
  cfg->tau_max = c.controller.tau_max;
  copy6(g.location.alpha1, cfg->location_alpha1);
  copy6(g.location.alpha2, cfg->location_alpha2);
  copy6(g.location.eps, cfg->location_eps);
  copy6(g.speed.alpha1, cfg->speed_alpha1);
  copy6(g.speed.alpha2, cfg->speed_alpha2);
  copy6(g.speed.eps, cfg->speed_eps);
  cfg->sigma = c.thrusters.sigma;
  cfg->xi = c.thrusters.xi;
  cfg->event_triggered = 1u;
}

int uuvtrack_thr8_init(const uuvtrack_thr8_config* cfg) {
  fw::heavy::Config& c = g_config.emplaceFrom(fw::heavy::defaultConfig);
  bool event_triggered = true;
  if (cfg != nullptr) {
    uuvtrack::DualLoopIsmcParams<float>& g = c.controller.ismc;
    c.controller.period = cfg->period;
    c.controller.tau_max = cfg->tau_max;
    set6(g.location.alpha1, cfg->location_alpha1);
    set6(g.location.alpha2, cfg->location_alpha2);
    set6(g.location.eps, cfg->location_eps);
    set6(g.speed.alpha1, cfg->speed_alpha1);
    set6(g.speed.alpha2, cfg->speed_alpha2);
    set6(g.speed.eps, cfg->speed_eps);
    c.thrusters.sigma = cfg->sigma;
    c.thrusters.xi = cfg->xi;
    event_triggered = cfg->event_triggered != 0u;
  }
  const uuvtrack::ValidationResult valid = fw::heavy::validateTunable(c);
  if (!valid.ok) {
    for (int i = 0; i < uuvtrack::ValidationResult::kFieldCapacity; ++i)
      g_error_field[i] = valid.field[i];
    return UUVTRACK_ERR_PARAMETERS;
  }
  g_error_field[0] = '\0';
  fw::heavy::build(g_controller, c, event_triggered);
  return UUVTRACK_OK;
}

int uuvtrack_thr8_reset(void) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  g_controller.get().reset();
  return UUVTRACK_OK;
}

int uuvtrack_thr8_step(float t, const float eta[6], const float nu[6],
                       const uuvtrack_reference* ref, float u_out[UUVTRACK_THR8_N],
                       uint8_t sent_out[UUVTRACK_THR8_N]) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  if (eta == nullptr || nu == nullptr || ref == nullptr) return UUVTRACK_ERR_ARGUMENT;
  uuvtrack::Reference<float> r;
  r.eta_d = toVec6(ref->eta_d);
  r.eta_d_dot = toVec6(ref->eta_d_dot);
  r.eta_d_ddot = toVec6(ref->eta_d_ddot);
  Controller& c = g_controller.get();
  const fw::heavy::VecN& u = fw::heavy::controllerStep(c, t, toVec6(eta), toVec6(nu), r);
  const auto& s = c.outputStatus();
  for (int i = 0; i < kN; ++i) {
    if (u_out != nullptr) u_out[i] = u(i);
    if (sent_out != nullptr) sent_out[i] = s.sent[static_cast<std::size_t>(i)] ? 1u : 0u;
  }
  return c.status().input_rejected ? UUVTRACK_REJECTED : UUVTRACK_OK;
}

int uuvtrack_thr8_get_status(uuvtrack_thr8_status* out) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  if (out == nullptr) return UUVTRACK_ERR_ARGUMENT;
  const Controller& c = g_controller.get();
  const auto& s = c.outputStatus();
  for (int i = 0; i < kN; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out->u_computed[i] = s.u_computed(i);
    out->u_sent[i] = s.u_sent(i);
    out->command_count[i] = s.commands[k];
    out->sent[i] = s.sent[k] ? 1u : 0u;
    out->saturated[i] = s.saturated[k] ? 1u : 0u;
  }
  copy6(c.status().tau_computed, out->tau_computed);
  copy6(s.tau_sent, out->tau_sent);
  copy6(c.status().nu_d, out->nu_d);
  out->input_rejected = c.status().input_rejected ? 1u : 0u;
  out->rejected_samples = c.status().rejected_samples;
  return UUVTRACK_OK;
}

const char* uuvtrack_thr8_last_error(void) { return g_error_field; }

}  // extern "C"
