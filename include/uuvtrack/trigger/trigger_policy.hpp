#pragma once
/// \file
/// The trigger policies of the event-trigger gate: when a channel's candidate command is
/// different enough from the held one to be sent. docs/equations.md, T-1 .. T-5.
#include "uuvtrack/core/describe.hpp"

namespace uuvtrack {

/// How the gate decides, per channel, with the static margin
///     g_i = sigma_i |v_i| + xi_i - |held_i - v_i|
/// of the value v_i it compares (the candidate tau_i, or its filtered value):
enum class TriggerPolicy : unsigned char {
  /// Ju et al. 2025, eq. (39)-(41): an event when g_i <= 0.
  kStatic = 0,
  /// Girard 2015 (IEEE TAC 60(7), "Dynamic triggering mechanisms for event-triggered
  /// control"), per channel and sampled: an event when eta_i + theta g_i <= 0, where the
  /// internal variable eta_i >= 0 integrates the margin, d eta/dt = -lambda eta + g. A
  /// margin saved while the command is steady lets short excursions (noise) pass.
  kDynamic = 1,
  /// The static rule on a first-order low-pass of the candidate (time constant
  /// filter_time_constant); what is sent is the filtered value. Noise on the measurements
  /// moves the candidate sample by sample; the filter keeps it from firing the gate.
  kFiltered = 2,
  /// The static rule, confirmed: an event when g_i <= 0 held, with the same sign of
  /// tau_i - held_i, at confirm_samples consecutive samples; it sends the latest tau_i.
  /// White noise crosses the threshold at single samples and with random sign; a real
  /// change of the command stays across it.
  kConfirmed = 3,
};

/// A set of trigger rules fixed at compile time, one bit per TriggerPolicy. A gate compiles
/// only the rules of its set (EventTriggerGate's `Rules`), so a firmware image links only the
/// rule it runs. The static rule is in every set: the time-triggered gate uses it.
using TriggerRuleSet = unsigned;
constexpr TriggerRuleSet triggerRuleBit(TriggerPolicy p) {
  return TriggerRuleSet(1) << static_cast<unsigned>(p);
}
/// The set of the rules P..., the static rule included: kTriggerRules<TriggerPolicy::kFiltered>.
template <TriggerPolicy... P>
inline constexpr TriggerRuleSet kTriggerRules = (triggerRuleBit(TriggerPolicy::kStatic) | ... |
                                                 triggerRuleBit(P));
/// Every rule: the default of every gate (the simulator, the Python module).
inline constexpr TriggerRuleSet kAllTriggerRules =
    kTriggerRules<TriggerPolicy::kDynamic, TriggerPolicy::kFiltered, TriggerPolicy::kConfirmed>;
constexpr bool hasTriggerRule(TriggerRuleSet set, TriggerPolicy p) {
  return (set & triggerRuleBit(p)) != 0;
}

inline constexpr EnumTable<TriggerPolicy, 4> kTriggerPolicyNames = {{
    {TriggerPolicy::kStatic, "static", paramDoc("the paper's rule, eq. (39)-(41)")},
    {TriggerPolicy::kDynamic, "dynamic",
     paramDoc("Girard's dynamic rule: a filtered margin lets short excursions pass")},
    {TriggerPolicy::kFiltered, "filtered",
     paramDoc("the static rule on a low-pass filtered command (sent filtered)")},
    {TriggerPolicy::kConfirmed, "confirmed",
     paramDoc("the static rule held with one sign at confirm_samples samples in a row")},
}};

/// Parameters of the policy, the same for every channel of a gate. The member initializers
/// are the shipped default (the confirmed rule over 2 samples, with limit events); paper()
/// is the rule of eq. (39)-(41) as printed.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct TriggerPolicyParams {
  using Scalar = Scalar_;
  TriggerPolicy kind = TriggerPolicy::kConfirmed;
  Scalar theta = Scalar(1);
  Scalar lambda = Scalar(1);
  Scalar filter_time_constant = Scalar(0.3);
  bool event_at_limit = true;
  Scalar confirm_samples = Scalar(2);
  Scalar max_hold = Scalar(0);

  /// The paper's rule, eq. (39)-(41): static, no limit events.
  static constexpr TriggerPolicyParams paper() {
    TriggerPolicyParams p{};
    p.kind = TriggerPolicy::kStatic;
    p.event_at_limit = false;
    return p;
  }

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.choice(UUVTRACK_NVP(p, kind), kTriggerPolicyNames, "which trigger rule the gate applies");
    v.number(
        UUVTRACK_NVP(p, theta),
        positive("-", "dynamic: weight of the static margin in eta + theta g <= 0", Scalar(1e6)));
    v.number(UUVTRACK_NVP(p, lambda),
             positive("1/s", "dynamic: decay rate of the internal variable eta", Scalar(1e3)));
    v.number(UUVTRACK_NVP(p, filter_time_constant),
             nonNegative("s", "filtered: time constant of the command's low-pass (0: static)",
                         Scalar(1e3)));
    v.number(UUVTRACK_NVP(p, confirm_samples),
             between("-",
                     "confirmed: consecutive samples at which the static rule must hold with one "
                     "sign (a fraction rounds up; 1: static)",
                     Scalar(1), Scalar(100)));
    v.number(
        UUVTRACK_NVP(p, max_hold),
        nonNegative("s",
                    "also an event when a channel's command has been held this long, as an "
                    "ESC that stops a motor whose command is not refreshed needs (0: no limit; "
                    "docs/equations.md T-6, not in the paper)",
                    Scalar(1e4)));
    v.flag(UUVTRACK_NVP(p, event_at_limit),
           "also an event when the candidate reaches the thrust limit and the held value is not "
           "there (the relative threshold would hold up to sigma tau_max short of it; "
           "docs/equations.md T-5, not in the paper)");
  }
};

}  // namespace uuvtrack
