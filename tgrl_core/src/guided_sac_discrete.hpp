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
// The baselines COSIL, ADVISOR and PBRS (cosil.cpp, advisor.cpp, pbrs.cpp) are subclasses that
// fill in the protected hooks below; the defaults are the plain learner above.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "guided_common.hpp"
#include "networks.hpp"
#include "tgrl_core/algorithm.hpp"

namespace tgrl {

/// Clipped double-Q: the element-wise min of the twin heads in column blocks `head` and `head + 1`
/// (K columns each) of a critic output whose K-action heads lie side by side.
inline torch::Tensor twin_min(const torch::Tensor& q, int64_t head, int64_t K) {
  return torch::min(q.narrow(1, head * K, K), q.narrow(1, (head + 1) * K, K));
}

/// The shared SAC keys with the gridworld defaults (entropy 1, 10% random actions, task-only
/// Q_R: with soft_q false the entropy weight only regularizes the actors, so dithering earns no
/// value on sparse-reward gridworlds).
struct DiscreteSacConfig : SacCommonConfig {
  static DiscreteSacConfig from(ConfigReader& r);
};

class GuidedSacDiscrete : public GuidedLearner {
 public:
  GuidedSacDiscrete(std::string name, const AlgorithmContext& ctx, DiscreteSacConfig cfg, Guidance g);
  std::unique_ptr<Actor> make_actor(PolicyId which) override;
  Stats update(const SequenceBatch& batch) override;
  std::string save_state() const override;
  void load_state(const std::string& bytes) override;
  void save_policy(const std::string& path) const override;
  void load_policy(const std::string& path) override;
  double gamma() const override { return cfg_.gamma; }

 protected:
  /// One batch as update() sees it: packed inputs, transition indices, and the clipped teacher
  /// log-probabilities at every position (N x K).
  struct BatchView {
    const SequenceBatch& b;
    const PackedInput& in;
    const torch::Tensor &cur, &nxt, &done, &log_t;
  };
  /// Does the whole update instead of the SAC step when it returns true (PBRS's first phase).
  virtual bool replace_update(const BatchView& v, Stats& st) { return false; }
  /// The reward in Q_R's target (M values; PBRS: shaped). Default: the stored task reward.
  virtual torch::Tensor task_reward(const BatchView& v, torch::Tensor reward) { return reward; }
  /// The main actor's loss from its per-transition SAC loss `sac` (M) and its log-probabilities
  /// at the current positions `logp_c` (M x K, with gradient). ADVISOR mixes in the cross-entropy.
  virtual torch::Tensor actor_loss(const BatchView& v, const torch::Tensor& sac, const torch::Tensor& logp_c,
                                   Stats& st) {
    return sac.mean();
  }
  /// After the actor step, with pi's probabilities at the current positions (M x K, detached,
  /// from before the step). COSIL moves its coefficient here.
  virtual void after_actor(const BatchView& v, const torch::Tensor& p_c, Stats& st) {}
  /// Extra checkpoint strings (key, value); on load the same keys are read back and handed over.
  virtual StringList extra_state() const { return {}; }
  virtual void restore_extra_state(const StringList& s) {}
  /// An acting handle on `net` (sampling with this learner's epsilon).
  std::unique_ptr<Actor> seq_actor(SeqNet net) const;
  PackedInput to_input(const SequenceBatch& b) const;

  DiscreteSacConfig cfg_;
  int64_t K_;
  GuidedNetworks nets_;
  int64_t updates_ = 0;
};

}  // namespace tgrl
