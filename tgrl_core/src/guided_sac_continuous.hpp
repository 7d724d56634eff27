// Recurrent soft actor-critic for Box actions with teacher guidance: SAC with a fixed entropy
// coefficient, continuous TGRL, and the TSL / fixed-coefficient baselines (private header: torch).
//
// Actions live in the normalized box [-1, 1]^n inside the learner (env action = mid + half * x);
// the actor is a tanh-squashed diagonal Gaussian, x = tanh(u), u ~ N(mu(h), sigma(h)), log sigma
// clamped to [log_std_min, log_std_max]; deterministic: x = tanh(mu). Critics take the
// normalized action as an extra input of their MLP head, Q(h, x) (twin heads).
//
// Teacher labels (n means, n stds, env units) are mapped into the normalized box too
// (m' = clamp((m - mid) / half, -1, 1), s' = max(s / half, teacher_std_min)), so the imitation
// reward does not depend on the action's units:
//   l(x | o^T) = clip( reduce_i log N(x_i; m'_i, s'_i), -ce_clip, ce_clip )
// with reduce = the mean over the n dimensions (default, so the scale does not grow with n and one
// ce_clip / alpha serves any action size) or their sum (ce_reduce: sum, the joint log-density).
// Sampled actions x ~ pi are reparameterized, so l and the critics pass gradients to the actor.
//   Q_R target  y_R = r + gamma (1-d) [min Q_R^tgt(h', x') - beta_q log pi(x'|h')],  x' ~ pi(h')
//   Q_I target  y_I =     gamma (1-d) [l(x' | o'^T) + min Q_I^tgt(h', x')]           (future steps)
//   pi loss   = E_h [beta log pi(x|h) - w_R min Q_R(h,x) - c (l(x|o^T) + min Q_I(h,x))], x ~ pi(h)
//   pi_R loss = E_h [beta log pi_R(x|h) - min Q_R(h,x)],                          x ~ pi_R(h)
// Both actors use this update's critics before their step (as the discrete learner).
// TSL supervised: the forward KL(teacher || pi) per dimension in pre-tanh coordinates, the
// teacher mapped there by atanh(m') and the delta method s' / (1 - m'^2) (the inverse of how
// SquashedGaussianActor::last_distribution reports pi as a Gaussian), averaged over dimensions.
// Proposition 3 with continuous actions: task-only heads Q^pi, Q^pi_R as the discrete learner;
// V^p(h) = E_{x'~p} Q^p(h, x') from estimator_samples reparameterized samples (the first one is
// the actor's own sample, so one sample costs nothing extra).
#pragma once
#include <ATen/CPUGeneratorImpl.h>

#include <memory>
#include <string>

#include "guided_common.hpp"
#include "networks.hpp"
#include "tgrl_core/algorithm.hpp"

namespace tgrl {

struct ContinuousSacConfig : SacCommonConfig {
  double log_std_min = -5.0, log_std_max = 2.0;
  double teacher_std_min = 0.2;  // floor of the teacher's std in normalized units (half-ranges)
  bool ce_mean = true;           // ce_reduce: mean (true) or sum over action dimensions
  int64_t estimator_samples = 1; // actions per policy for V^p(h) in the Proposition 3 estimator
  /// critic_heads: independent (default) gives each twin of a critic its own MLP head on the shared
  /// encoder/LSTM, so the clipped double-Q minimum is over two independently fit estimates; shared
  /// puts all twins on one MLP (its last layer only differs), which let the actor exploit
  /// overestimation on the 20-D hand actions.
  bool independent_twins = true;
  /// init_policy: a policy.pt written by save_policy whose weights start the actor (and pi_R),
  /// e.g. to continue a teacher at a harder goal range. Only the actor: critics, optimizers and the
  /// buffer start fresh, so actor_warmup_updates (critic-only updates before the actors move) lets
  /// the new critics fit the loaded policy before it follows their gradients.
  std::string init_policy;
  /// init_policy_new_inputs: this run's (flat) observation has this many values more than the
  /// policy file's, appended at its end (e.g. 10 for env.axis_features on a teacher trained
  /// without them). Their first-layer weights start at zero, so the loaded actor acts exactly as
  /// saved until learning gives them weight. 0 (default): the observations must match.
  int64_t init_policy_new_inputs = 0;
  int64_t actor_warmup_updates = 0;
  /// The paper's Shadow Hand settings: entropy 0.01, no random actions, soft values (SAC), LSTM 128,
  /// observation embedding 128, action embedding 16, MLP [512, 256, 128].
  ContinuousSacConfig();
  static ContinuousSacConfig from(ConfigReader& r);
};

/// Affine map between env action units and the normalized box [-1, 1]^n.
struct ActionScale {
  explicit ActionScale(const ActionSpec& a);  // throws std::invalid_argument on a bad Box
  int64_t n;
  Vec mid, half;
  torch::Tensor mid_t, half_t;  // [1, n]
};

/// Acts with a squashed-Gaussian SeqNet actor (head out = [mu, log sigma]); carries the LSTM state
/// and the previous (normalized) action. last_distribution(): n means then n stds in env units,
/// the delta-method Gaussian of the squashed policy: mean = mid + half tanh(mu) (the
/// deterministic action), std = half (1 - tanh(mu)^2) sigma (the format of ActionDist::flat).
class SquashedGaussianActor : public Actor {
 public:
  SquashedGaussianActor(SeqNet net, int64_t obs_size, const ActionSpec& spec, double log_std_min,
                        double log_std_max, double epsilon);
  void reset() override;
  Vec act(const Vec& obs, bool deterministic, std::mt19937_64& rng) override;
  Vec last_distribution() const override { return dist_; }

 private:
  SeqNet net_;
  ActionScale scale_;
  int64_t obs_size_;
  double lo_, hi_, eps_;
  std::tuple<torch::Tensor, torch::Tensor> state_;
  torch::Tensor prev_;
  Vec dist_;
};

/// A deployable squashed-Gaussian actor file: the weights plus what is needed to rebuild it.
struct ActorFile {
  ObsSpec obs;
  ActionSpec action;
  NetConfig net;
  double log_std_min = -5, log_std_max = 2;
};
void save_actor_file(const std::string& path, SeqNet& net, const ActorFile& meta);
/// Throws std::runtime_error naming the path for a missing, corrupt or foreign file.
SeqNet load_actor_file(const std::string& path, ActorFile& meta);
/// Why an actor file does not fit observations `obs` (called `obs_name` in the message) and
/// actions `act`; empty when it fits.
std::string actor_file_mismatch(const ActorFile& meta, const ObsSpec& obs, const std::string& obs_name,
                                const ActionSpec& act);

/// A bad `init_policy` file (missing, corrupt, or built for another observation, action or network).
struct InitPolicyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GuidedSacContinuous : public GuidedLearner {
 public:
  GuidedSacContinuous(std::string name, const AlgorithmContext& ctx, ContinuousSacConfig cfg, Guidance g);
  std::unique_ptr<Actor> make_actor(PolicyId which) override;
  Stats update(const SequenceBatch& batch) override;
  std::string save_state() const override;
  void load_state(const std::string& bytes) override;
  void save_policy(const std::string& path) const override;
  void load_policy(const std::string& path) override;  // throws InitPolicyError (a runtime_error)
  double gamma() const override { return cfg_.gamma; }

 private:
  struct Sample {
    torch::Tensor mu, log_std, x, logp;  // [N, n] x3, [N]
  };
  Sample sample(SeqNet& net, const PackedInput& in);
  void load_init_policy(const std::string& path);  // throws InitPolicyError
  /// Checks an actor file against this learner (observation, or it minus `extra` new ones;
  /// actions; network; log_std bounds) and copies its weights into pi, and into pi_R if `into_aux`.
  void copy_actor_file(const std::string& path, int64_t extra, bool into_aux);
  PackedInput to_input(const SequenceBatch& b) const;
  ContinuousSacConfig cfg_;
  ActionScale scale_;
  int64_t n_;
  GuidedNetworks nets_;
  at::Generator gen_;  // the update's noise (its state is checkpointed)
  int64_t updates_ = 0;
};

}  // namespace tgrl
