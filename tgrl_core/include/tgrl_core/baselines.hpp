// The torch-free pieces of the baselines of baselines.md (COSIL, ADVISOR-off, PBRS): the rules
// that balance reward and teacher, on plain numbers, so they can be checked by hand. The learners
// themselves are guided discrete SACs (tgrl_core/src/{cosil,advisor,pbrs}.cpp).
#pragma once
#include <cstdint>
#include <string>

namespace tgrl {

/// COSIL (Nguyen et al. 2022): the coefficient c of `r - c H^X` is tuned like SAC's temperature
/// to hold the divergence at a target D_bar: loss on log c is `L = -c (H^X - D_bar)` (so c rises
/// when H^X > D_bar), one Adam step on log c per batch (the same update as torch::optim::Adam
/// with its defaults, on one scalar), then c is clamped to [coef_min, coef_max].
struct CosilConfig {
  double target = 1.0;      // D_bar (nats of clipped cross-entropy)
  double coef_init = 0.01;  // c at the start
  double lr = 3e-3;         // Adam step size on log c
  double coef_min = 0.01, coef_max = 3.0;
};

class CosilCoefficient {
 public:
  explicit CosilCoefficient(CosilConfig cfg);  // throws std::invalid_argument on a bad config
  double coef() const;
  double log_coef() const { return log_c_; }
  const CosilConfig& config() const { return cfg_; }
  /// One step for a batch divergence `hx`; returns dL/dlog c = -c (hx - D_bar). A non-finite
  /// `hx` is skipped (returns 0, nothing changes).
  double step(double hx);
  std::string serialize() const;
  void deserialize(const std::string& s);

 private:
  CosilConfig cfg_;
  double log_c_, m_ = 0, v_ = 0;
  int64_t t_ = 0;
};

/// ADVISOR's per-state weight of the imitation loss, TGRL's version:
/// `w = exp(-tau KL(pi_bar || pi_aux))`, `KL = sum_a pi_bar(a) (clip(log pi_bar(a)) - clip(log pi_aux(a)))`
/// with both logs clipped to [-ce_clip, ce_clip] (terms with pi_bar(a) = 0 vanish, so a one-hot
/// teacher gives `KL = -clip(log pi_aux(a*))`), floored at 0 so that w <= 1.
/// `teacher` and `aux_logp` hold K values each.
double advisor_weight(int64_t K, const float* teacher, const float* aux_logp, double tau, double ce_clip);

/// PBRS (Walsman et al. 2023): `r' = r + k (gamma V_f(h') - V_f(h))`, with `V_f(h') = 0` when h' is
/// terminal (`not_done` 0; a time limit is not terminal: V_f(h') is kept) and k = `potential_scale`
/// (1: PBRS, 0: no shaping). One rule for plain numbers (tests) and tensors (the learner, pbrs.cpp).
template <class T>
T pbrs_shaped_reward(const T& r, double gamma, const T& v_next, const T& v_cur, const T& not_done, double k = 1.0) {
  return r + k * (gamma * not_done * v_next - v_cur);
}

}  // namespace tgrl
