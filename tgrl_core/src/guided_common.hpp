// What the guided soft actor-critics (discrete and continuous) share (private header: torch):
// the guidance kinds, the shared SAC keys, the balancing coefficient with its dual-step
// bookkeeping, and the checkpoint format of a set of networks and optimizers.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "networks.hpp"
#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/config.hpp"
#include "tgrl_core/lagrange.hpp"
#include "tgrl_core/replay_buffer.hpp"

namespace tgrl {

/// How the main actor balances reward and teacher.
struct Guidance {
  // Cosil, Advisor, Pbrs: the baselines of baselines.md (cosil.cpp, advisor.cpp, pbrs.cpp).
  enum class Kind { RewardOnly, Tgrl, Fixed, TslRl, TslSupervised, Cosil, Advisor, Pbrs } kind = Kind::Tgrl;
  double fixed_coef = 0.0;
  LagrangeConfig lagrange;
  // Greedy: returns of deterministic rollouts of pi and pi_R on the same seeds (the authors'
  // prototype compares deterministic evaluations), `estimate_episodes` each per iteration.
  enum class Estimator { Buffer, MonteCarlo, Greedy } estimator = Estimator::Buffer;
  int64_t estimate_episodes = 5;
  bool lambda_per_update = true;  // false: one dual step per iteration (Algorithm 1 literally)
  bool has_aux() const { return kind == Kind::Tgrl; }
  /// Q_I critic and imitation reward in the actor's objective.
  bool has_imitation() const {
    return kind == Kind::Tgrl || kind == Kind::Fixed || kind == Kind::TslRl || kind == Kind::Cosil;
  }
  bool has_reward_critic() const { return kind != Kind::TslRl && kind != Kind::TslSupervised; }
  /// A separate imitation policy trained by cross-entropy to the teacher (ADVISOR's pi_aux, PBRS's pi_f).
  bool has_imitation_policy() const { return kind == Kind::Advisor || kind == Kind::Pbrs; }
  /// The imitation policy's task critic Q_f (PBRS).
  bool has_prior_critic() const { return kind == Kind::Pbrs; }
  bool needs_teacher() const { return has_imitation() || has_imitation_policy() || kind == Kind::TslSupervised; }
};

/// The keys every guided SAC reads from the `algo:` section; each learner sets its own defaults.
struct SacCommonConfig {
  double gamma = 0.9;
  double tau = 0.005;
  double lr = 3e-4;
  double entropy = 1.0;   // fixed entropy weight beta
  double epsilon = 0.1;   // uniform-random action probability while collecting
  double ce_clip = 18.0;  // log pi_bar clipped to [-ce_clip, ce_clip]
  double grad_clip = 0.0; // max gradient norm (0: off)
  bool soft_q = false;    // entropy bonus inside the Q_R target (SAC's soft values)
  /// Discount of the imitation critic Q_I (the teacher's cross-entropy over future steps);
  /// `read` sets it to `gamma` unless `imitation_gamma` is given. 0: the teacher term is the
  /// current step's cross-entropy only (a diagnostic; the paper's objective sums it over time).
  double imitation_gamma = -1.0;
  double gamma_i() const { return imitation_gamma < 0.0 ? gamma : imitation_gamma; }
  NetConfig net;
  /// Reads the keys above (the current values are the defaults); `net` from the `net:` child.
  void read(ConfigReader& r);
};

/// The balancing coefficient c, the multiplier lambda and the dual-step bookkeeping.
class GuidanceControl {
 public:
  explicit GuidanceControl(const Guidance& g);
  const Guidance& guidance() const { return g_; }
  double coef() const;
  double lambda() const { return g_.kind == Guidance::Kind::Tgrl ? lagrange_.lambda() : 0.0; }
  /// True when each update must estimate D on its batch (TGRL with the Proposition 3 estimator).
  bool wants_buffer_estimate() const { return g_.has_aux() && g_.estimator == Guidance::Estimator::Buffer; }
  /// One batch's Proposition 3 estimate `diff` and the spread of its task-value targets: a dual
  /// step now (per update) or accumulated for end_iteration. Returns the normalized D applied (0
  /// when accumulated).
  double on_batch_estimate(double diff, double spread);
  /// Every gradient update calls this; with the Monte-Carlo estimator and `lambda_step: update`
  /// the iteration's dual step is then taken once per update of the iteration (as the buffer
  /// estimator steps), with that iteration's one Monte-Carlo D.
  void on_update() {
    if (g_.has_aux() && g_.estimator != Guidance::Estimator::Buffer) ++iter_count;
  }
  /// Greedy estimator: the rollouts per iteration the trainer is to make with each policy (0 otherwise).
  int64_t estimate_episodes() const {
    return g_.has_aux() && g_.estimator == Guidance::Estimator::Greedy ? g_.estimate_episodes : 0;
  }
  /// Greedy estimator: this iteration's returns of pi and pi_R (paired by seed), used by end_iteration.
  void set_estimate_returns(const std::vector<double>& main, const std::vector<double>& aux);
  /// Per-iteration dual step: Monte-Carlo (the episodes just collected, half pi, half pi_R),
  /// Greedy (the returns set above), or the accumulated buffer estimates when stepping once per
  /// iteration.
  void end_iteration(const std::vector<const Episode*>& collected);
  /// Checkpoint strings ("lagrange" and the dual accumulators).
  std::string serialize_lagrange() const { return lagrange_.serialize(); }
  void deserialize_lagrange(const std::string& s) { lagrange_.deserialize(s); }
  double iter_diff_sum = 0, iter_spread_sum = 0;  // per-iteration dual step accumulators
  int64_t iter_count = 0;

 private:
  /// The Monte-Carlo-style step on (policy, return) pairs: D = mean of pi's minus mean of pi_R's,
  /// normalized by the spread of all of them, taken once per update since the last iteration
  /// (`lambda_step: update`) or once; no step unless both policies have returns.
  void step_on_returns(const std::vector<std::pair<PolicyId, double>>& returns);
  std::vector<std::pair<PolicyId, double>> est_;  // the greedy estimator's returns for end_iteration
  Guidance g_;
  LagrangeMultiplier lagrange_;
};

/// What both guided SACs share as an Algorithm: the name, the guidance and its GuidanceControl,
/// to which the dual-state overrides forward (the learners add the networks and the updates).
class GuidedLearner : public Algorithm {
 public:
  GuidedLearner(std::string name, const AlgorithmContext& ctx, const Guidance& g)
      : name_(std::move(name)), ctx_(ctx), g_(g), control_(g) {}
  std::string name() const override { return name_; }
  bool collects_with_aux() const override { return g_.has_aux(); }
  bool needs_teacher() const override { return g_.needs_teacher(); }
  void end_iteration(const std::vector<const Episode*>& collected) override { control_.end_iteration(collected); }
  int64_t estimate_episodes() const override { return control_.estimate_episodes(); }
  void set_estimate_returns(const std::vector<double>& main, const std::vector<double>& aux) override {
    control_.set_estimate_returns(main, aux);
  }
  double coef() const override { return control_.coef(); }
  double lambda() const override { return control_.lambda(); }

 protected:
  std::string name_;
  AlgorithmContext ctx_;
  const Guidance g_;  // fixed at construction: the learners read what exists from it
  GuidanceControl control_;
};

using ModuleList = std::vector<std::pair<const char*, SeqNet*>>;
using OptimizerList = std::vector<std::pair<const char*, std::unique_ptr<torch::optim::Adam>*>>;
using TensorList = std::vector<std::pair<const char*, torch::Tensor*>>;

/// The networks and optimizers of a guided learner; which exist depends on the guidance kind.
struct GuidedNetworks {
  SeqNet pi{nullptr}, pi_aux{nullptr}, q_r{nullptr}, q_r_tgt{nullptr}, q_i{nullptr}, q_i_tgt{nullptr};
  SeqNet pi_imit{nullptr}, q_f{nullptr}, q_f_tgt{nullptr};  // baselines: imitation policy, its task critic
  std::unique_ptr<torch::optim::Adam> opt_pi, opt_aux, opt_q, opt_imit, opt_f;
  std::vector<torch::Tensor> q_params;  // Q_R's then Q_I's (one Adam)
  /// Creates, in this order (so a seed gives the same weights): pi (out `pi_out`); Q_R and its
  /// target ((6 with pi_R, else 2) x head_width outputs); Q_I and its target (2 x head_width);
  /// pi_R; the imitation policy (pi_out); Q_f and its target (2 x head_width); and the Adams. Every net takes `action_in` previous-action inputs; critics take
  /// `critic_extra` extra head inputs (the action, for continuous critics); `critic_groups` > 1
  /// gives the critics that many independent MLP heads (SeqNet head_groups; head_width 1 only).
  void build(const ObsSpec& obs, const Guidance& g, const NetConfig& net, double lr, int64_t action_in,
             int64_t pi_out, int64_t head_width, int64_t critic_extra, int64_t critic_groups = 1);
  /// Polyak step (weight `tau`) of the targets of the critics that exist, Q_R's then Q_I's (the
  /// baselines' Q_f is stepped by its own learner).
  void soft_update_critics(double tau);
  ModuleList modules();
  OptimizerList optimizers();
};

/// Packed tensors of a batch: observations shaped as `obs`, the given previous-action input.
PackedInput packed_input(const SequenceBatch& b, const ObsSpec& obs, torch::Tensor prev_action);

/// Every present network and optimizer by key, the dual state, the update counter, the
/// algorithm's name and any `extra` tensors (e.g. a generator state), as bytes (null entries are
/// skipped).
using StringList = std::vector<std::pair<std::string, std::string>>;
std::string save_guided_state(const ModuleList& modules, const OptimizerList& optimizers,
                              const GuidanceControl& control, int64_t updates, const std::string& name,
                              const TensorList& extra = {}, const StringList& strings = {});
/// The inverse; refuses a checkpoint of another algorithm. `strings` names the keys to read back
/// (their values are overwritten).
void load_guided_state(const std::string& bytes, const ModuleList& modules, const OptimizerList& optimizers,
                       GuidanceControl& control, int64_t& updates, const std::string& name,
                       const TensorList& extra = {}, StringList* strings = nullptr);

void write_string(torch::serialize::OutputArchive& ar, const std::string& key, const std::string& s);
std::string read_string(torch::serialize::InputArchive& ar, const std::string& key);

/// Adam on `params` with the learner's rate; backward, optional gradient clipping and the step.
void optimize(torch::optim::Adam& opt, const torch::Tensor& loss, const std::vector<torch::Tensor>& params,
              double grad_clip);

}  // namespace tgrl
