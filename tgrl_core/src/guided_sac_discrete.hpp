// Recurrent discrete soft actor-critic with teacher guidance: the shared machinery of TGRL and
// of the RL-only, TSL and fixed-coefficient baselines (private header: includes torch).
//
// Critics: Q_R (task reward; soft twin heads w.r.t. pi for the actors, plus task-only twin heads
// w.r.t. pi and w.r.t. pi_R for the Proposition 3 estimator when pi_R exists) and Q_I (imitation reward, twin heads). Following the
// authors' prototype, Q_I covers future steps only and the actor adds the current step's clipped
// log pi_bar(a|o^T) exactly, from the stored teacher label:
//   Q_R target  y_R = r + gamma (1 - d) sum_a' pi(a'|h') [min Q_R^tgt(h',a') - beta_q log pi(a'|h')]
//               (beta_q = beta with soft_q, else 0)
//   Q_I target  y_I =     gamma (1 - d) sum_a' pi(a'|h') [clip(log pi_bar(a'|o'^T)) + min Q_I^tgt(h',a')]
//   pi loss   = E_h sum_a pi(a|h) [beta log pi(a|h) - w_R Q_R(h,a) - c (clip(log pi_bar(a|o^T)) + Q_I(h,a))]
//   pi_R loss = E_h sum_a pi_R(a|h) [beta log pi_R(a|h) - Q_R(h,a)]      (Q_R w.r.t. pi, as the paper)
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "networks.hpp"
#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/lagrange.hpp"

namespace tgrl {

struct DiscreteSacConfig {
  double gamma = 0.9;
  double tau = 0.005;
  double lr = 3e-4;
  double entropy = 1.0;   // fixed entropy weight beta
  double epsilon = 0.1;   // uniform-random action probability while collecting
  double ce_clip = 18.0;  // log pi_bar clipped to [-ce_clip, ce_clip]
  double grad_clip = 0.0; // max gradient norm (0: off)
  /// true: SAC's soft values (entropy bonus in the Q_R target). false: the entropy weight only
  /// regularizes the actors and Q_R is the task value of pi (expected SARSA), so dithering earns
  /// no value on sparse-reward gridworlds.
  bool soft_q = false;
  NetConfig net;
  /// Reads the shared keys; `extra` lets a variant read its own keys from the same section.
  static DiscreteSacConfig from(ConfigReader& r);
};

/// How the main actor balances reward and teacher.
struct Guidance {
  enum class Kind { RewardOnly, Tgrl, Fixed, TslRl, TslSupervised } kind = Kind::Tgrl;
  double fixed_coef = 0.0;
  LagrangeConfig lagrange;
  enum class Estimator { Buffer, MonteCarlo } estimator = Estimator::Buffer;
  bool lambda_per_update = true;  // false: one dual step per iteration (Algorithm 1 literally)
};

class GuidedSacDiscrete : public Algorithm {
 public:
  GuidedSacDiscrete(std::string name, const AlgorithmContext& ctx, DiscreteSacConfig cfg, Guidance g);
  std::string name() const override { return name_; }
  bool collects_with_aux() const override { return has_aux_; }
  bool needs_teacher() const override { return has_imitation_ || g_.kind == Guidance::Kind::TslSupervised; }
  std::unique_ptr<Actor> make_actor(PolicyId which) override;
  Stats update(const SequenceBatch& batch) override;
  void end_iteration(const std::vector<const Episode*>& collected) override;
  double coef() const override;
  double lambda() const override { return g_.kind == Guidance::Kind::Tgrl ? lagrange_.lambda() : 0.0; }
  std::string save_state() const override;
  void load_state(const std::string& bytes) override;
  void save_policy(const std::string& path) const override;
  double gamma() const override { return cfg_.gamma; }

 private:
  PackedInput to_input(const SequenceBatch& b) const;
  /// Every network and optimizer by checkpoint key (one list for save and load).
  std::vector<std::pair<const char*, SeqNet*>> modules();
  std::vector<std::pair<const char*, std::unique_ptr<torch::optim::Adam>*>> optimizers();
  std::string name_;
  AlgorithmContext ctx_;
  DiscreteSacConfig cfg_;
  Guidance g_;
  int64_t K_;
  bool has_aux_, has_imitation_, has_reward_critic_;
  SeqNet pi_{nullptr}, pi_aux_{nullptr}, q_r_{nullptr}, q_r_tgt_{nullptr}, q_i_{nullptr}, q_i_tgt_{nullptr};
  std::unique_ptr<torch::optim::Adam> opt_pi_, opt_aux_, opt_q_;
  LagrangeMultiplier lagrange_;
  double iter_diff_sum_ = 0, iter_spread_sum_ = 0;  // per-iteration dual step accumulators
  int64_t iter_count_ = 0, updates_ = 0;
};

}  // namespace tgrl
