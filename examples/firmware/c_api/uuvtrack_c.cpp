// The C facade of uuvtrack_c.h: one uuvtrack::StaticController<float, kind> in static
// storage, the kind fixed at compile time (UUVTRACK_C_KIND, a uuvtrack_kind value; default
// EDLISMC), so the image links only that controller's code.
#include "uuvtrack_c.h"

#include <cstddef>

#include "static_instance.hpp"
#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/control/static_controller.hpp"

#ifndef UUVTRACK_C_KIND
#define UUVTRACK_C_KIND UUVTRACK_KIND_EDLISMC
#endif

namespace {

using Vec6 = uuvtrack::Vector6<float>;
constexpr uuvtrack::ControllerKind kKind = static_cast<uuvtrack::ControllerKind>(UUVTRACK_C_KIND);
static_assert(static_cast<unsigned>(kKind) <= 3u, "UUVTRACK_C_KIND must be a uuvtrack_kind");
using ControllerC = uuvtrack::StaticController<float, kKind>;

fw::StaticInstance<ControllerC> g_controller;
// The path of the field that failed validate(), copied out of the result (.bss: empty).
char g_error_field[uuvtrack::ValidationResult::kFieldCapacity];

Vec6 toVec6(const float x[UUVTRACK_C_DOF]) { return Eigen::Map<const Vec6>(x); }

void copy6(const Vec6& v, float out[UUVTRACK_C_DOF]) {
  for (int i = 0; i < UUVTRACK_C_DOF; ++i) out[i] = v(i);
}

}  // namespace

extern "C" {

int uuvtrack_init(uuvtrack_kind kind) {
  if (static_cast<uuvtrack::ControllerKind>(kind) != kKind) return UUVTRACK_ERR_ARGUMENT;
  const uuvtrack::ControllerParams<float> params = uuvtrack::defaultControllerParams<float>(kKind);
  const uuvtrack::ValidationResult valid = uuvtrack::validate(params);
  if (!valid.ok) {
    for (int i = 0; i < uuvtrack::ValidationResult::kFieldCapacity; ++i)
      g_error_field[i] = valid.field[i];
    return UUVTRACK_ERR_PARAMETERS;
  }
  g_error_field[0] = '\0';
  g_controller.emplace(params);
  return UUVTRACK_OK;
}

int uuvtrack_reset(void) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  g_controller.get().reset();
  return UUVTRACK_OK;
}

int uuvtrack_step(float t, const float eta[UUVTRACK_C_DOF], const float nu[UUVTRACK_C_DOF],
                  const uuvtrack_reference* ref, float tau_out[UUVTRACK_C_DOF]) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  if (eta == nullptr || nu == nullptr || ref == nullptr) return UUVTRACK_ERR_ARGUMENT;
  uuvtrack::Reference<float> r;
  r.eta_d = toVec6(ref->eta_d);
  r.eta_d_dot = toVec6(ref->eta_d_dot);
  r.eta_d_ddot = toVec6(ref->eta_d_ddot);
  ControllerC& c = g_controller.get();
  const Vec6& tau = c.update(t, toVec6(eta), toVec6(nu), r);
  if (tau_out != nullptr) copy6(tau, tau_out);
  return c.status().input_rejected ? UUVTRACK_REJECTED : UUVTRACK_OK;
}

int uuvtrack_get_status(uuvtrack_status* out) {
  if (!g_controller.constructed()) return UUVTRACK_ERR_NOT_INITIALISED;
  if (out == nullptr) return UUVTRACK_ERR_ARGUMENT;
  const ControllerC& c = g_controller.get();
  const uuvtrack::ControllerStatus<float>& s = c.status();
  copy6(s.tau_computed, out->tau_computed);
  copy6(s.tau_sent, out->tau_sent);
  copy6(s.nu_d, out->nu_d);
  copy6(s.s_location, out->s_location);
  copy6(s.s_speed, out->s_speed);
  for (std::size_t i = 0; i < UUVTRACK_C_DOF; ++i) {
    out->event_count[i] = c.outputStatus().count[i];
    out->triggered[i] = s.triggered[i] ? 1u : 0u;
    out->saturated[i] = s.saturated[i] ? 1u : 0u;
  }
  out->near_gimbal_lock = s.attitude == uuvtrack::AttitudeStatus::kNearGimbalLock ? 1u : 0u;
  out->input_rejected = s.input_rejected ? 1u : 0u;
  out->rejected_samples = s.rejected_samples;
  return UUVTRACK_OK;
}

const char* uuvtrack_last_error(void) { return g_error_field; }

}  // extern "C"
