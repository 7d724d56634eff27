// Episode replay buffer shared by pi and pi_R. Sampling returns sequences already packed in
// time-major order (PackedSequence layout), so no network ever computes on padding.
#pragma once
#include <cstdint>
#include <deque>
#include <array>
#include <iosfwd>
#include <random>
#include <vector>

#include "tgrl_core/types.hpp"

namespace tgrl {

/// Which policy collected an episode.
enum class PolicyId : int { Main = 0, Aux = 1, Random = 2 };

/// One episode of L actions. Observations and teacher labels are stored for the L+1 visited
/// histories (index t = 0..L), so the last one can be bootstrapped from after a time limit.
struct Episode {
  Vec obs;       // (L+1) x obs_size
  Vec teacher;   // (L+1) x dist_size: the teacher's distribution at each visited step
  Vec actions;   // L x action_size
  Vec rewards;   // L
  bool terminated = false;  // last step entered a terminal state
  bool truncated = false;   // stopped by the time limit
  bool success = false;
  PolicyId policy = PolicyId::Main;
  int64_t length() const { return static_cast<int64_t>(rewards.size()); }
  double total_return() const {
    double r = 0;
    for (float x : rewards) r += x;
    return r;
  }
};

/// A batch of B sequences in packed (time-major, longest first) order.
/// "Positions" are histories h_t (N of them); "transitions" are (h_t, a_t, r_t, h_{t+1}) (M).
struct SequenceBatch {
  int64_t num_sequences = 0;
  std::vector<int64_t> batch_sizes;  // per packed time step, non-increasing (PackedSequence)
  // Per position (N rows):
  Vec obs;          // N x obs_size
  Vec prev_action;  // N x action_size (action taken before h_t; zeros at an episode's start)
  Vec has_prev;     // N: 0 at an episode's first step, else 1
  Vec teacher;      // N x dist_size
  // Per transition (M rows):
  std::vector<int64_t> cur;   // position of h_t
  std::vector<int64_t> next;  // position of h_{t+1}
  Vec action;                 // M x action_size
  Vec reward;                 // M
  Vec done;                   // M: 1 where h_{t+1} is terminal (no bootstrap)
  Vec gamma_t;                // M: gamma^t, t the step index within the episode
  Vec weight;                 // M: estimator weights: sum_i weight_i x_i is an unbiased estimate of
                              //    E_episode[sum_t x_t] for any per-step x (inverse inclusion probability)
  std::vector<int64_t> policy;  // M: PolicyId of the collecting policy
  int64_t num_positions() const { return static_cast<int64_t>(has_prev.size()); }
  int64_t num_transitions() const { return static_cast<int64_t>(reward.size()); }
};

struct ReplayConfig {
  int64_t capacity_steps = 1000000;  // oldest episodes are dropped beyond this many transitions
  int64_t window = 0;                // 0: sample whole episodes; >0: windows of at most this many steps
  /// With windows: true draws the episode uniformly (then the window's start uniformly within it),
  /// so short episodes weigh as much as long ones, as whole-episode sampling does; false draws the
  /// start uniformly over all stored steps.
  bool window_per_episode = false;
  /// Hindsight relabelling (HER, "future" strategy): each sampled sequence, with this probability,
  /// has its goal replaced in every position by the goal achieved at a uniformly drawn later step
  /// of the same episode, and its rewards recomputed (see GoalSpace). 0: off (no extra RNG draws).
  double her_ratio = 0.0;
  GoalSpace goals;  // required (valid()) when her_ratio > 0
};

class ReplayBuffer {
 public:
  ReplayBuffer(int64_t obs_size, int64_t action_size, int64_t dist_size, ReplayConfig cfg);
  /// Checks sizes and finiteness; throws InvalidInput on a malformed episode (nothing is stored).
  void add(Episode ep);
  int64_t num_episodes() const { return static_cast<int64_t>(episodes_.size()); }
  int64_t num_steps() const { return steps_; }
  const std::deque<Episode>& episodes() const { return episodes_; }
  /// Samples `batch` sequences uniformly (episodes, or windows starting uniformly over steps).
  SequenceBatch sample(int64_t batch, double gamma, std::mt19937_64& rng) const;
  /// Packs the given sequences (episode index, first step, number of steps); `weights[i]` is the
  /// estimator weight of every step of sequence i.
  SequenceBatch pack(const std::vector<std::array<int64_t, 3>>& seqs, double gamma,
                     const std::vector<double>& weights) const;
  /// The same, with sequence i relabelled to the goal achieved at observation index `goal_from[i]`
  /// of its episode (-1: keep the stored goal).
  SequenceBatch pack(const std::vector<std::array<int64_t, 3>>& seqs, double gamma,
                     const std::vector<double>& weights, const std::vector<int64_t>& goal_from) const;

  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  /// pack() with a weight for each step of each sequence (`weights[i][k]`: step k of sequence i).
  SequenceBatch pack_weighted(const std::vector<std::array<int64_t, 3>>& seqs, double gamma,
                              const std::vector<std::vector<double>>& weights,
                              const std::vector<int64_t>& goal_from) const;
  int64_t obs_size_, action_size_, dist_size_;
  ReplayConfig cfg_;
  std::deque<Episode> episodes_;
  int64_t steps_ = 0;
};

}  // namespace tgrl
