// The Lagrange multiplier of TGRL and the estimators of D = J_R(pi) - J_R(pi_R). Torch-free, so
// the dual update is unit-tested on exact tabular quantities.
#pragma once
#include <cstdint>
#include <string>

namespace tgrl {

/// Proposition 3 (Shenfeld et al. 2023): over tuples (s, a, t) from the replay buffer,
///   J_R(pi) - J_R(pi_R) = E_rho[ gamma^t (A_{pi_R}(s,a) - A_pi(s,a)) ],
/// with A_p(s,a) = Q^p(s,a) - sum_a' p(a'|s) Q^p(s,a'). Discrete actions; row i of the K-wide
/// arrays belongs to tuple i. `weight[i]` turns the sample mean into a per-episode sum (1/B for
/// B whole episodes). Returns sum_i weight_i gamma_t_i (A_aux - A_main).
double performance_difference(int64_t n, int64_t K, const float* weight, const float* gamma_t,
                              const int64_t* action, const float* q_main, const float* pi_main,
                              const float* q_aux, const float* pi_aux);
/// The same sum from per-tuple advantage estimates (continuous actions: A_p(s,a) = Q^p(s,a) minus
/// a sampled estimate of V^p(s)): sum_i weight_i gamma_t_i (adv_aux_i - adv_main_i).
double performance_difference(int64_t n, const float* weight, const float* gamma_t, const float* adv_main,
                              const float* adv_aux);

struct LagrangeConfig {
  double alpha = 3.0;        // upper bound of c = alpha / (1 + lambda)
  double lambda_init = 9.0;  // c starts at 0.3
  double mu = 3e-3;          // step size on the normalized difference
  double scale_decay = 0.99; // EMA decay of the normalizer
};

/// lambda >= 0 with the dual step  lambda <- max(0, lambda - mu * D / scale).
/// Normalization (the paper leaves it open): `scale` is a bias-corrected exponential moving
/// average of a spread of task values supplied with each step (the trainer passes the standard
/// deviation of the batch's Q_R targets, i.e. of the discounted return-to-go). D and that spread
/// share the reward's units, so D / scale is invariant to any positive rescaling of the reward,
/// and one mu serves every task.
class LagrangeMultiplier {
 public:
  explicit LagrangeMultiplier(LagrangeConfig cfg = {});
  double lambda() const { return lambda_; }
  double coef() const { return cfg_.alpha / (1.0 + lambda_); }
  double scale() const;
  /// One dual step. Returns the normalized difference D / scale that was applied.
  double step(double diff, double spread_sample);
  /// Fixed-coefficient ablation: lambda never moves.
  void freeze(bool f) { frozen_ = f; }
  std::string serialize() const;
  void deserialize(const std::string& s);

 private:
  LagrangeConfig cfg_;
  double lambda_;
  double ema_ = 0.0, ema_weight_ = 0.0;  // bias-corrected EMA of the spread
  bool frozen_ = false;
};

}  // namespace tgrl
