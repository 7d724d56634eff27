// The training loop of Algorithm 1: collect N episodes (half with pi, half with pi_R when the
// algorithm has one) into one buffer, run K updates, let the algorithm take its dual step,
// evaluate, log, checkpoint. It sees environments only through the Env interface, so the same
// loop runs in-process or over ROS.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/config.hpp"
#include "tgrl_core/env.hpp"
#include "tgrl_core/replay_buffer.hpp"
#include "tgrl_core/teacher.hpp"

namespace tgrl {

struct TrainConfig {
  int64_t env_steps = 10000;         // budget of training environment steps
  int64_t episodes_per_iter = 5;     // N_collect
  int64_t updates_per_iter = 500;    // N_update
  int64_t batch = 32;                // sequences per update
  int64_t start_episodes = 5;        // updates start once the buffer holds this many episodes
  int64_t eval_every = 5;            // iterations between evaluations
  int64_t eval_episodes = 20;        // deterministic episodes per evaluation
  int64_t final_eval_episodes = 100; // deterministic episodes of the final evaluation
  int64_t checkpoint_every = 10;     // iterations between checkpoints (0: only at the end)
  bool checkpoint_buffer = true;     // store the replay buffer too (needed for an exact resume)
  /// Keep each checkpoint's deployable policy as `<out>/policies/policy_<env_steps>.pt` besides
  /// rewriting `policy.pt`: a run's snapshots, to pick a policy afterwards on episodes of one's
  /// own (scripts/pick_policy) instead of taking the last one.
  bool keep_policies = false;
  double target_success = 0.95;      // report env steps and wall time to this eval success
  bool stop_at_target = false;       // end training at the first evaluation reaching the target
  /// Environments collecting each iteration's episodes in parallel threads (1: serial, the
  /// reference behaviour). With more, every episode samples its actions from its own RNG seeded
  /// from its episode seed, so a run depends on the number of collectors, never on thread timing.
  int64_t collectors = 1;
  ReplayConfig replay;
  static TrainConfig from(ConfigReader r);
};

struct EvalResult {
  double success_rate = 0, mean_return = 0, mean_length = 0;
  int64_t episodes = 0;
  std::vector<std::pair<std::string, double>> info;  // averaged Env::episode_info()
  /// Discrete: fraction of steps where argmax pi == argmax teacher. Box: mean over steps and
  /// dimensions of |a_pi - teacher mean| (env units; lower is closer).
  double agreement = 0;
};

/// One episode of an evaluation, for a per-episode record (tgrl_eval --csv).
struct EvalEpisode {
  uint64_t seed = 0;
  Episode episode;
  std::vector<std::pair<std::string, double>> info;  // Env::episode_info() after it
  double agreement = 0;
};

/// Episode seeds of the periodic evaluations (seed i: base + i) and of the final evaluation, the
/// same for every run and method.
inline constexpr uint64_t kEvalSeedBase = 1000000007ULL;
inline constexpr uint64_t kFinalSeedBase = 2000000011ULL;

/// The teacher's per-episode seed for an episode whose env seed is `episode_seed` (run_episode's
/// derivation; the ROS teacher node uses the same one, so both ways of training agree).
inline uint64_t teacher_seed(uint64_t episode_seed) { return episode_seed ^ 0x9E3779B97F4A7C15ULL; }

/// Runs one episode with `actor`, labelling every visited step with the teacher (if any).
Episode run_episode(Env& env, Teacher* teacher, Actor& actor, uint64_t seed, bool deterministic,
                    std::mt19937_64& rng, PolicyId who, double* agreement = nullptr);

class Trainer {
 public:
  Trainer(TrainConfig cfg, std::unique_ptr<Env> env, std::unique_ptr<Env> eval_env,
          std::unique_ptr<Teacher> teacher, std::unique_ptr<Algorithm> algo, std::string out_dir, uint64_t seed);
  /// Trains until the budget; writes metrics.csv, final_eval.json, policy.pt and checkpoints
  /// (policy.pt is rewritten at each checkpoint too).
  void run();
  /// One iteration (collect, update, dual step, maybe evaluate/checkpoint). False once the budget is spent.
  bool iterate();
  /// `episodes` episodes of the main policy on seeds seed_base + i, greedy (or, with
  /// deterministic false, sampled as when collecting, from an RNG seeded with seed_base); each
  /// episode is appended to `detail` if given.
  EvalResult evaluate(int64_t episodes, uint64_t seed_base, bool deterministic = true,
                      std::vector<EvalEpisode>* detail = nullptr);
  /// Adds a parallel collector (an env and its teacher, which may be null for teacher-free
  /// algorithms) next to the main env; run_setup adds train.collectors - 1 of them.
  void add_collector(std::unique_ptr<Env> env, std::unique_ptr<Teacher> teacher);
  void save_checkpoint(const std::string& path) const;
  /// Writes the algorithm's deployable policy (Algorithm::save_policy) to `path` atomically: a
  /// temporary file, then a rename, so a reader or a kill never leaves a partial file. With an
  /// output directory, every checkpoint also writes `policy.pt` this way, so a long run's latest
  /// actor can be copied out (and loaded with algo.init_policy) before the run ends.
  void save_policy(const std::string& path) const;
  void load_checkpoint(const std::string& path);
  std::string checkpoint_path() const { return out_dir_ + "/checkpoint.tgrl"; }
  int64_t env_steps() const { return env_steps_; }
  int64_t iterations() const { return iterations_; }
  Algorithm& algorithm() { return *algo_; }
  const Algorithm& algorithm() const { return *algo_; }
  const TrainConfig& config() const { return cfg_; }
  /// The evaluation environment (evaluate() runs on it).
  const Env& eval_env() const { return *eval_env_; }
  // Progress after the last iterate() (the ROS learner publishes it as training statistics).
  int64_t episodes() const { return episodes_; }
  int64_t updates() const { return updates_; }
  int64_t dropped_episodes() const { return dropped_; }  // aborted (EpisodeAborted), not trained on
  double wall_seconds() const { return wall(); }
  double updates_per_s() const { return update_seconds_ > 0 ? static_cast<double>(updates_) / update_seconds_ : 0.0; }
  double train_success() const { return recent_success_; }
  double train_return() const { return recent_return_; }
  double aux_success() const { return recent_aux_success_; }
  double aux_return() const { return recent_aux_return_; }
  const Stats& last_stats() const { return last_stats_; }
  /// Every statistic of the last iteration's updates, averaged over them (empty if it made none).
  /// Each metrics row also writes these to stats.csv, one (key, value) per line.
  const Stats& iteration_stats() const { return iter_stats_; }
  /// The evaluation run by the last iterate(), or nullptr if it ran none.
  const EvalResult* last_eval() const { return evaluated_ ? &last_eval_ : nullptr; }
  /// Whether the last iterate() wrote checkpoint_path().
  bool checkpointed() const { return checkpointed_; }
  /// Progress lines go here (stdout by default).
  std::function<void(const std::string&)> log = nullptr;

 private:
  void write_metrics_row(const EvalResult& ev);
  std::vector<Episode> collect_parallel();
  struct Collector {
    std::unique_ptr<Env> env;
    std::unique_ptr<Teacher> teacher;
  };
  std::vector<Collector> collectors_;
  void write_final(const EvalResult& ev);
  /// policy.pt, and with keep_policies a copy of it under policies/ named by the env step.
  void save_policies() const;
  double wall() const;
  /// The algorithm's greedy estimator rollouts (k seeds, pi and pi_R each), handed to it; their mean
  /// returns and env steps go into the iteration's statistics.
  void estimate_rollouts(int64_t k);
  TrainConfig cfg_;
  std::unique_ptr<Env> env_, eval_env_;
  std::unique_ptr<Teacher> teacher_;
  std::unique_ptr<Algorithm> algo_;
  std::unique_ptr<Actor> actor_main_, actor_aux_;
  ReplayBuffer buffer_;
  std::string out_dir_;
  std::mt19937_64 rng_;
  double start_time_;  // steady clock seconds at construction or resume
  int64_t env_steps_ = 0, episodes_ = 0, iterations_ = 0, updates_ = 0;
  int64_t steps_to_target_ = -1;
  double wall_to_target_ = -1, wall_offset_ = 0, update_seconds_ = 0;
  double recent_success_ = 0, recent_return_ = 0;  // over the last iteration's main-policy episodes
  double recent_aux_success_ = 0, recent_aux_return_ = 0;  // ... and its pi_R episodes
  Stats last_stats_, iter_stats_;
  int64_t dropped_ = 0;
  bool evaluated_ = false, checkpointed_ = false;
  EvalResult last_eval_;
  std::string metrics_csv_;  // everything written to metrics.csv (restored on resume)
  std::string stats_csv_;    // ... and to stats.csv
};

}  // namespace tgrl
