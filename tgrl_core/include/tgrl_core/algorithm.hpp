// The agent/algorithm interface: acting handles with recurrent state, updates on packed
// sequence batches, and serialized state. Implementations (torch) live in tgrl_core/src.
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tgrl_core/config.hpp"
#include "tgrl_core/registry.hpp"
#include "tgrl_core/replay_buffer.hpp"
#include "tgrl_core/types.hpp"

namespace tgrl {

/// Acts with one of the algorithm's policies and carries its recurrent state and previous action.
class Actor {
 public:
  virtual ~Actor() = default;
  /// Clears the recurrent state (start of an episode).
  virtual void reset() = 0;
  /// Samples (or, if deterministic, takes the mode of) an action for the current observation.
  virtual Vec act(const Vec& obs, bool deterministic, std::mt19937_64& rng) = 0;
  /// The policy's action distribution at the last act() call (for logging / agreement).
  virtual Vec last_distribution() const = 0;
};

/// Named scalars from one update, in a fixed order per algorithm (CSV-friendly).
using Stats = std::vector<std::pair<std::string, double>>;

struct AlgorithmContext {
  ObsSpec obs;
  ActionSpec action;
  uint64_t seed = 0;  // initializes the networks
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string name() const = 0;
  /// True when half of the episodes are to be collected with the auxiliary policy pi_R.
  virtual bool collects_with_aux() const { return false; }
  /// True when the update needs the teacher's labels (everything except RL-only).
  virtual bool needs_teacher() const { return true; }
  virtual std::unique_ptr<Actor> make_actor(PolicyId which) = 0;
  virtual Stats update(const SequenceBatch& batch) = 0;
  /// Called once per iteration with the episodes just collected.
  virtual void end_iteration(const std::vector<const Episode*>& collected) { (void)collected; }
  /// Episodes per iteration the trainer is to roll out with each of pi and pi_R, deterministic
  /// actions, on the same seeds, for the algorithm's estimate of J_R(pi) - J_R(pi_R) (TGRL's
  /// `estimator: greedy`); 0: none. Not stored, not trained on, not counted in train.env_steps.
  virtual int64_t estimate_episodes() const { return 0; }
  /// Their returns (seed i at index i), handed over before end_iteration.
  virtual void set_estimate_returns(const std::vector<double>& main, const std::vector<double>& aux) {
    (void)main, (void)aux;
  }
  /// The balancing coefficient c and the multiplier lambda (0 where not applicable).
  virtual double coef() const { return 0.0; }
  virtual double lambda() const { return 0.0; }
  /// The whole learning state (networks, optimizers, targets, lambda, counters) as bytes.
  virtual std::string save_state() const = 0;
  virtual void load_state(const std::string& bytes) = 0;
  /// Saves only the main policy (a deployable student snapshot).
  virtual void save_policy(const std::string& path) const = 0;
  /// Loads a file written by save_policy (an algorithm of the same config) into the main policy,
  /// leaving the rest of the learning state as it is: to evaluate a run's saved snapshots
  /// (tgrl_eval). Throws std::runtime_error naming the file if it is missing, corrupt or made for
  /// another network; the policy is then unchanged. Default: not supported (throws).
  virtual void load_policy(const std::string& path);
  virtual double gamma() const = 0;
};

/// Algorithm factories read their own keys from the `algo:` section (minus `name`).
using AlgorithmRegistry = Registry<Algorithm, const AlgorithmContext&, ConfigReader&>;
const AlgorithmRegistry& algorithm_registry();
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmContext& ctx, ConfigReader section);

}  // namespace tgrl

namespace tgrl {
/// Sets torch's intra-op threads (1 is fastest for these small networks, and deterministic).
void set_compute_threads(int n);
}  // namespace tgrl
