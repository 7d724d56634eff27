#include "tgrl_core/trainer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "tgrl_core/checkpoint.hpp"

namespace tgrl {

namespace fs = std::filesystem;

TrainConfig TrainConfig::from(ConfigReader r) {
  TrainConfig c;
  c.env_steps = r.get_int("env_steps", c.env_steps, 1, int64_t(1) << 40);
  c.episodes_per_iter = r.get_int("episodes_per_iter", c.episodes_per_iter, 1, 1 << 20);
  c.updates_per_iter = r.get_int("updates_per_iter", c.updates_per_iter, 0, 1 << 24);
  c.batch = r.get_int("batch", c.batch, 1, 1 << 16);
  c.start_episodes = r.get_int("start_episodes", c.start_episodes, 1, 1 << 24);
  c.eval_every = r.get_int("eval_every", c.eval_every, 1, 1 << 24);
  c.eval_episodes = r.get_int("eval_episodes", c.eval_episodes, 1, 1 << 20);
  c.final_eval_episodes = r.get_int("final_eval_episodes", c.final_eval_episodes, 1, 1 << 20);
  c.checkpoint_every = r.get_int("checkpoint_every", c.checkpoint_every, 0, 1 << 24);
  c.checkpoint_buffer = r.get_bool("checkpoint_buffer", c.checkpoint_buffer);
  c.keep_policies = r.get_bool("keep_policies", c.keep_policies);
  c.target_success = r.get_double("target_success", c.target_success, 0.0, 1.0);
  c.stop_at_target = r.get_bool("stop_at_target", c.stop_at_target);
  c.collectors = r.get_int("collectors", c.collectors, 1, 256);
  c.replay.capacity_steps = r.get_int("buffer_steps", c.replay.capacity_steps, 1, int64_t(1) << 40);
  c.replay.window = r.get_int("window", c.replay.window, 0, 1 << 20);
  c.replay.window_per_episode = r.get_enum("window_sampling", "steps", {"steps", "episodes"}) == "episodes";
  c.replay.her_ratio = r.get_double("her_ratio", c.replay.her_ratio, 0.0, 1.0);
  r.finish();
  return c;
}

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
constexpr uint64_t kEstimateSeedBase = 3000000019ULL;  // + iteration * 100003 + i: the greedy estimator's episodes

// An episode lost on the way (EpisodeAborted: a remote sim or teacher timed out, a label is
// missing) is never trained on or scored. `attempt(k)` runs try k (0, 1, ...); each loss is
// reported to `dropped(what)` and tried again, and the 10th loss of one episode is rethrown.
template <class Attempt, class Dropped>
Episode retry_lost(Attempt&& attempt, Dropped&& dropped) {
  constexpr int kTries = 10;
  for (int k = 0;; ++k) {
    try {
      return attempt(k);
    } catch (const EpisodeAborted& e) {
      dropped(std::string(e.what()));
      if (k + 1 >= kTries) throw;
    }
  }
}

// The `dropped` argument of retry_lost for the trainer's own thread: counts the loss in `dropped`
// and logs "dropped <what>: <reason>".
auto count_dropped(int64_t& dropped, const std::function<void(const std::string&)>& log, const char* what) {
  return [&dropped, &log, what](const std::string& reason) {
    ++dropped;
    if (log) log(std::string("dropped ") + what + ": " + reason);
  };
}

// The replay settings with the env's goal space filled in when hindsight relabelling is on.
ReplayConfig with_goals(ReplayConfig rc, const Env& env) {
  if (rc.her_ratio > 0) {
    rc.goals = env.goal_space();
    if (!rc.goals.valid())
      throw std::invalid_argument("train.her_ratio: env '" + env.name() +
                                  "' has no goal space in its learner observation (hindsight relabelling needs the goal "
                                  "and the achieved goal there, e.g. hand_pen with env.observe: privileged and "
                                  "env.axis_features: false)");
  }
  return rc;
}

// The per-key means of a sequence of update statistics, keys in first-seen order.
class StatsMean {
 public:
  void add(const Stats& s) {
    for (const auto& kv : s) {
      size_t i = 0;
      while (i < sum_.size() && sum_[i].first != kv.first) ++i;
      if (i == sum_.size()) sum_.emplace_back(kv.first, 0.0), n_.push_back(0);
      sum_[i].second += kv.second;
      ++n_[i];
    }
  }
  Stats mean() const {
    Stats m = sum_;
    for (size_t i = 0; i < m.size(); ++i) m[i].second /= static_cast<double>(n_[i]);
    return m;
  }

 private:
  Stats sum_;
  std::vector<int64_t> n_;
};
}  // namespace

Episode run_episode(Env& env, Teacher* teacher, Actor& actor, uint64_t seed, bool deterministic,
                    std::mt19937_64& rng, PolicyId who, double* agreement) {
  const int64_t dist = env.action_spec().dist_size();
  Episode ep;
  ep.policy = who;
  Observation o = env.reset(seed);
  if (teacher) teacher->reset(teacher_seed(seed));
  actor.reset();
  // A deferred (remote) teacher is asked once, after the episode; the agreement statistic then
  // needs the actor's per-step output kept until the labels are in.
  const bool deferred = teacher && teacher->deferred();
  std::vector<Vec> acted;  // deferred + agreement: per step the actor's distribution (discrete) or action
  double agree = 0;
  auto agreement_of = [&](const Vec& actor_out, const Vec& d) {
    if (env.action_spec().discrete()) return argmax(actor_out) == argmax(d) ? 1.0 : 0.0;
    double s = 0;  // Box: mean |a - teacher mean| over the dimensions (env units)
    for (size_t i = 0; i < actor_out.size(); ++i) s += std::abs(actor_out[i] - d[i]);
    return s / static_cast<double>(actor_out.size());
  };
  auto label = [&](const Observation& ob) {
    if (deferred) return Vec();
    Vec d = teacher ? teacher->act(ob.teacher).flat() : Vec(dist, 1.0f / static_cast<float>(dist));
    ep.teacher.insert(ep.teacher.end(), d.begin(), d.end());
    return d;
  };
  for (;;) {
    ep.obs.insert(ep.obs.end(), o.student.begin(), o.student.end());
    // Act before asking the teacher: a remote teacher (ROS) labels while the actor computes.
    Vec a = actor.act(o.student, deterministic, rng);
    Vec d = label(o);
    if (agreement) {
      Vec out = env.action_spec().discrete() ? actor.last_distribution() : a;
      if (deferred)
        acted.push_back(std::move(out));
      else
        agree += agreement_of(out, d);
    }
    StepResult r = env.step(a);
    ep.actions.insert(ep.actions.end(), a.begin(), a.end());
    ep.rewards.push_back(static_cast<float>(r.reward));
    o = std::move(r.obs);
    if (r.terminated || r.truncated) {
      ep.terminated = r.terminated;
      ep.truncated = r.truncated && !r.terminated;
      ep.success = r.success;
      ep.obs.insert(ep.obs.end(), o.student.begin(), o.student.end());
      label(o);
      break;
    }
  }
  if (deferred) {
    const size_t n = static_cast<size_t>(ep.length()) + 1;  // every observation, the final one included
    const std::vector<ActionDist> labels = teacher->episode_labels(n);
    if (labels.size() != n)
      throw EpisodeAborted("teacher returned " + std::to_string(labels.size()) + " labels for " +
                           std::to_string(n) + " observations");
    for (size_t i = 0; i < n; ++i) {
      Vec d = labels[i].flat();
      if (static_cast<int64_t>(d.size()) != dist)
        throw EpisodeAborted("teacher label " + std::to_string(i) + " has " + std::to_string(d.size()) +
                             " values, expected " + std::to_string(dist));
      if (agreement && i < acted.size()) agree += agreement_of(acted[i], d);
      ep.teacher.insert(ep.teacher.end(), d.begin(), d.end());
    }
  }
  if (agreement) *agreement = agree / static_cast<double>(ep.length());
  return ep;
}

Trainer::Trainer(TrainConfig cfg, std::unique_ptr<Env> env, std::unique_ptr<Env> eval_env,
                 std::unique_ptr<Teacher> teacher, std::unique_ptr<Algorithm> algo, std::string out_dir,
                 uint64_t seed)
    : cfg_(cfg), env_(std::move(env)), eval_env_(std::move(eval_env)), teacher_(std::move(teacher)),
      algo_(std::move(algo)),
      buffer_(env_->student_obs_spec().size(), env_->action_spec().stored_size(), env_->action_spec().dist_size(),
              with_goals(cfg.replay, *env_)),
      out_dir_(std::move(out_dir)), rng_(seed), start_time_(now_s()) {
  if (algo_->needs_teacher() && !teacher_)
    throw std::invalid_argument("algorithm '" + algo_->name() + "' needs a teacher");
  if (cfg_.replay.her_ratio > 0 && algo_->needs_teacher())
    throw std::invalid_argument("train.her_ratio: algorithm '" + algo_->name() +
                                "' learns from teacher labels, which belong to the stored goal; hindsight relabelling "
                                "is for teacher-free algorithms (rl)");
  actor_main_ = algo_->make_actor(PolicyId::Main);
  if (algo_->collects_with_aux()) actor_aux_ = algo_->make_actor(PolicyId::Aux);
  log = [](const std::string& s) { std::cout << s << std::endl; };
  if (!out_dir_.empty()) fs::create_directories(out_dir_);
}

double Trainer::wall() const { return wall_offset_ + (now_s() - start_time_); }

void Trainer::add_collector(std::unique_ptr<Env> env, std::unique_ptr<Teacher> teacher) {
  if (!env) throw std::invalid_argument("add_collector: no env");
  if (algo_->needs_teacher() && !teacher)
    throw std::invalid_argument("add_collector: algorithm '" + algo_->name() + "' needs a teacher");
  collectors_.push_back({std::move(env), std::move(teacher)});
}

std::vector<Episode> Trainer::collect_parallel() {
  // The iteration's episodes (seed, collecting policy) are fixed up front from the trainer's RNG,
  // in the serial order; worker threads (the main env + each collector) take them in turn.
  const int64_t n = cfg_.episodes_per_iter;
  struct Job {
    uint64_t seed;
    bool aux;
  };
  std::vector<Job> jobs;
  for (int64_t i = 0; i < n; ++i) jobs.push_back({rng_(), actor_aux_ && ((episodes_ + i) % 2 == 1)});
  const size_t workers = collectors_.size() + 1;
  std::vector<std::unique_ptr<Actor>> mains, auxs;
  for (size_t w = 0; w < workers; ++w) {
    mains.push_back(algo_->make_actor(PolicyId::Main));
    auxs.push_back(actor_aux_ ? algo_->make_actor(PolicyId::Aux) : nullptr);
  }
  std::vector<Episode> out(static_cast<size_t>(n));
  std::atomic<int64_t> next{0};
  std::mutex mu;
  std::exception_ptr err;
  std::vector<std::string> drops;
  auto work = [&](size_t w) {
    Env& env = w == 0 ? *env_ : *collectors_[w - 1].env;
    Teacher* teacher = w == 0 ? teacher_.get() : collectors_[w - 1].teacher.get();
    for (int64_t i; (i = next++) < n;) {
      uint64_t seed = jobs[i].seed;
      const bool aux = jobs[i].aux;
      try {
        out[i] = retry_lost(
            [&](int k) {
              if (k > 0) seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;  // a derived seed
              std::mt19937_64 erng(seed ^ 0xD1B54A32D192ED03ULL);  // the episode's own action RNG
              return run_episode(env, teacher, aux ? *auxs[w] : *mains[w], seed, false, erng,
                                 aux ? PolicyId::Aux : PolicyId::Main);
            },
            [&](const std::string& what) {
              std::lock_guard<std::mutex> lk(mu);
              drops.push_back(what);
            });
      } catch (...) {
        std::lock_guard<std::mutex> lk(mu);
        if (!err) err = std::current_exception();
        next = n;
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (auto& t : threads) t.join();
  dropped_ += static_cast<int64_t>(drops.size());
  if (log)
    for (auto& d : drops) log("dropped an episode: " + d);
  if (err) std::rethrow_exception(err);
  for (auto& e : out) {
    env_steps_ += e.length();
    ++episodes_;
  }
  return out;
}

bool Trainer::iterate() {
  if (env_steps_ >= cfg_.env_steps) return false;
  // 1. Collect: alternate pi / pi_R by global episode count (half and half into one buffer).
  std::vector<Episode> fresh;
  evaluated_ = checkpointed_ = false;
  if (!collectors_.empty()) fresh = collect_parallel();
  for (int64_t i = 0; collectors_.empty() && i < cfg_.episodes_per_iter && env_steps_ < cfg_.env_steps; ++i) {
    const bool aux = actor_aux_ && (episodes_ % 2 == 1);
    Episode ep = retry_lost(
        [&](int) {  // each try draws a fresh seed from the trainer's RNG
          const uint64_t seed = rng_();
          return run_episode(*env_, teacher_.get(), aux ? *actor_aux_ : *actor_main_, seed, false, rng_,
                             aux ? PolicyId::Aux : PolicyId::Main);
        },
        count_dropped(dropped_, log, "an episode"));
    env_steps_ += ep.length();
    ++episodes_;
    fresh.push_back(std::move(ep));
  }
  // Training-episode statistics per collecting policy (main, aux).
  double succ[2] = {0, 0}, ret[2] = {0, 0};
  int n[2] = {0, 0};
  for (auto& e : fresh) {
    const int k = e.policy == PolicyId::Aux ? 1 : 0;
    succ[k] += e.success, ret[k] += e.total_return(), ++n[k];
  }
  if (n[0]) recent_success_ = succ[0] / n[0], recent_return_ = ret[0] / n[0];
  if (n[1]) recent_aux_success_ = succ[1] / n[1], recent_aux_return_ = ret[1] / n[1];
  for (auto& e : fresh) buffer_.add(e);
  std::vector<const Episode*> ptrs;
  for (auto& e : fresh) ptrs.push_back(&e);

  // 2. Update.
  iter_stats_.clear();
  if (buffer_.num_episodes() >= cfg_.start_episodes) {
    const double t0 = now_s();
    StatsMean mean;
    for (int64_t u = 0; u < cfg_.updates_per_iter; ++u) {
      SequenceBatch b = buffer_.sample(cfg_.batch, algo_->gamma(), rng_);
      last_stats_ = algo_->update(b);
      mean.add(last_stats_);
      ++updates_;
    }
    iter_stats_ = mean.mean();
    update_seconds_ += now_s() - t0;
  }
  // 3. Dual step (per-iteration estimators) and bookkeeping.
  if (const int64_t k = algo_->estimate_episodes(); k > 0) estimate_rollouts(k);
  algo_->end_iteration(ptrs);
  ++iterations_;
  const bool last = env_steps_ >= cfg_.env_steps;
  if (iterations_ % cfg_.eval_every == 0 || last) {
    EvalResult ev = evaluate(cfg_.eval_episodes, kEvalSeedBase);
    write_metrics_row(ev);
    last_eval_ = ev;
    evaluated_ = true;
    if (steps_to_target_ < 0 && ev.success_rate >= cfg_.target_success) {
      steps_to_target_ = env_steps_;
      wall_to_target_ = wall();
      if (cfg_.stop_at_target) cfg_.env_steps = env_steps_;
    }
  }
  if (!out_dir_.empty() && cfg_.checkpoint_every > 0 && iterations_ % cfg_.checkpoint_every == 0) {
    save_checkpoint(checkpoint_path());
    save_policies();
    checkpointed_ = true;
  }
  return env_steps_ < cfg_.env_steps;
}

void Trainer::estimate_rollouts(int64_t k) {
  // Deterministic rollouts of pi and of pi_R on the same k seeds (paired: the seed's map and
  // noise are shared), on the evaluation env; not stored, not trained on. Seeds follow from the
  // iteration count, so a resumed run draws the same ones.
  const PolicyId who[2] = {PolicyId::Main, PolicyId::Aux};
  std::vector<double> ret[2];
  double mean[2] = {0, 0};
  int64_t steps = 0;
  for (int w = 0; w < 2; ++w) {
    auto actor = algo_->make_actor(who[w]);
    for (int64_t i = 0; i < k; ++i) {
      const uint64_t seed = kEstimateSeedBase + static_cast<uint64_t>(iterations_) * 100003ULL + static_cast<uint64_t>(i);
      std::mt19937_64 erng(seed);  // deterministic actions draw nothing; kept for the interface
      Episode ep = retry_lost(
          [&](int) { return run_episode(*eval_env_, nullptr, *actor, seed, true, erng, who[w]); },
          count_dropped(dropped_, log, "an estimator episode (rerunning it)"));
      ret[w].push_back(ep.total_return());
      mean[w] += ep.total_return() / static_cast<double>(k);
      steps += ep.length();
    }
  }
  algo_->set_estimate_returns(ret[0], ret[1]);
  // stats.csv: what the dual step is about to use, and what the rollouts cost
  iter_stats_.emplace_back("estimate_return_main", mean[0]);
  iter_stats_.emplace_back("estimate_return_aux", mean[1]);
  iter_stats_.emplace_back("estimate_env_steps", static_cast<double>(steps));
}

EvalResult Trainer::evaluate(int64_t episodes, uint64_t seed_base, bool deterministic,
                             std::vector<EvalEpisode>* detail) {
  auto actor = algo_->make_actor(PolicyId::Main);
  std::mt19937_64 eval_rng(seed_base);  // deterministic actions use no randomness; keep training RNG untouched
  EvalResult r;
  std::map<std::string, double> info;
  std::vector<std::string> order;
  for (int64_t i = 0; i < episodes; ++i) {
    double agree = 0;
    // A lost episode is rerun with the same seed and RNG state, so the evaluation stays the one on
    // fixed seeds.
    const std::mt19937_64 rng_at_start = eval_rng;
    Episode ep = retry_lost(
        [&](int k) {
          if (k > 0) eval_rng = rng_at_start;
          return run_episode(*eval_env_, teacher_.get(), *actor, seed_base + static_cast<uint64_t>(i), deterministic,
                             eval_rng, PolicyId::Main, &agree);
        },
        count_dropped(dropped_, log, "an evaluation episode (rerunning it)"));
    r.success_rate += ep.success;
    r.mean_return += ep.total_return();
    r.mean_length += static_cast<double>(ep.length());
    r.agreement += agree;
    auto ep_info = eval_env_->episode_info();
    for (auto& kv : ep_info) {
      if (!info.count(kv.first)) order.push_back(kv.first);
      info[kv.first] += kv.second;
    }
    if (detail) detail->push_back({seed_base + static_cast<uint64_t>(i), std::move(ep), std::move(ep_info), agree});
  }
  const double n = static_cast<double>(episodes);
  r.episodes = episodes;
  r.success_rate /= n;
  r.mean_return /= n;
  r.mean_length /= n;
  r.agreement /= n;
  for (auto& k : order) r.info.emplace_back(k, info[k] / n);
  return r;
}

void Trainer::write_metrics_row(const EvalResult& ev) {
  auto stat = [&](const std::string& k) {
    for (auto& kv : last_stats_)
      if (kv.first == k) return kv.second;
    return std::nan("");
  };
  const double w = wall();
  if (metrics_csv_.empty())
    metrics_csv_ =
        "env_steps,episodes,iteration,updates,wall_s,eval_success,eval_return,eval_length,train_success,"
        "train_return,aux_success,aux_return,coef,lambda,loss_q,loss_pi,diff_norm,agreement,updates_per_s\n";
  std::ostringstream os;
  os << std::setprecision(6) << env_steps_ << ',' << episodes_ << ',' << iterations_ << ',' << updates_ << ','
     << w << ',' << ev.success_rate << ',' << ev.mean_return << ',' << ev.mean_length << ',' << recent_success_
     << ',' << recent_return_ << ',' << recent_aux_success_ << ',' << recent_aux_return_ << ',' << algo_->coef() << ',' << algo_->lambda() << ',' << stat("loss_q") << ','
     << stat("loss_pi") << ',' << stat("diff_norm") << ',' << ev.agreement << ','
     << (update_seconds_ > 0 ? static_cast<double>(updates_) / update_seconds_ : 0.0) << '\n';
  metrics_csv_ += os.str();
  if (!out_dir_.empty()) write_file_atomic(out_dir_ + "/metrics.csv", metrics_csv_);
  if (!iter_stats_.empty()) {
    if (stats_csv_.empty()) stats_csv_ = "env_steps,updates,key,value\n";
    std::ostringstream ss;
    ss << std::setprecision(6);
    for (const auto& kv : iter_stats_) ss << env_steps_ << ',' << updates_ << ',' << kv.first << ',' << kv.second << '\n';
    stats_csv_ += ss.str();
    if (!out_dir_.empty()) write_file_atomic(out_dir_ + "/stats.csv", stats_csv_);
  }
  // Progress line.
  const double frac = static_cast<double>(env_steps_) / static_cast<double>(cfg_.env_steps);
  const double eta = frac > 0 ? w * (1 - frac) / frac : 0;
  std::ostringstream pl;
  pl << std::fixed << std::setprecision(3) << "[" << algo_->name() << "] steps " << env_steps_ << "/"
     << cfg_.env_steps << " ep " << episodes_ << " success " << ev.success_rate << " return "
     << std::setprecision(1) << ev.mean_return << std::setprecision(3) << " train_success " << recent_success_
     << " c " << algo_->coef() << " lambda " << algo_->lambda() << " upd/s " << std::setprecision(1)
     << (update_seconds_ > 0 ? static_cast<double>(updates_) / update_seconds_ : 0.0) << " wall "
     << std::setprecision(0) << w << "s ETA " << eta << "s";
  if (log) log(pl.str());
}

void Trainer::write_final(const EvalResult& ev) {
  std::ostringstream js;
  js << std::setprecision(8) << "{\n"
     << "  \"algorithm\": \"" << algo_->name() << "\",\n"
     << "  \"env\": \"" << env_->name() << "\",\n"
     << "  \"success_rate\": " << ev.success_rate << ",\n"
     << "  \"mean_return\": " << ev.mean_return << ",\n"
     << "  \"mean_length\": " << ev.mean_length << ",\n"
     << "  \"episodes\": " << ev.episodes << ",\n"
     << "  \"teacher_agreement\": " << ev.agreement << ",\n";
  for (auto& kv : ev.info) js << "  \"" << kv.first << "\": " << kv.second << ",\n";
  js << "  \"env_steps\": " << env_steps_ << ",\n"
     << "  \"training_episodes\": " << episodes_ << ",\n"
     << "  \"updates\": " << updates_ << ",\n"
     << "  \"coef\": " << algo_->coef() << ",\n"
     << "  \"lambda\": " << algo_->lambda() << ",\n"
     << "  \"env_steps_to_target\": " << steps_to_target_ << ",\n"
     << "  \"wall_s_to_target\": " << wall_to_target_ << ",\n"
     << "  \"target_success\": " << cfg_.target_success << ",\n"
     << "  \"wall_s\": " << wall() << "\n}\n";
  write_file_atomic(out_dir_ + "/final_eval.json", js.str());
}

void Trainer::run() {
  while (iterate()) {
  }
  EvalResult ev = evaluate(cfg_.final_eval_episodes, kFinalSeedBase);
  if (log) {
    std::ostringstream os;
    os << "[" << algo_->name() << "] final: success " << ev.success_rate << " over " << ev.episodes
       << " episodes, return " << ev.mean_return << ", env steps " << env_steps_ << ", wall " << wall() << " s";
    log(os.str());
  }
  if (!out_dir_.empty()) {
    save_checkpoint(checkpoint_path());
    save_policies();
    write_final(ev);
  }
}

void Trainer::save_policy(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  algo_->save_policy(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": rename failed");
}

void Trainer::save_policies() const {
  save_policy(out_dir_ + "/policy.pt");
  if (!cfg_.keep_policies) return;
  // a byte copy of policy.pt (a second save would differ: the archive names its file), then a rename
  const std::string kept = out_dir_ + "/policies/policy_" + std::to_string(env_steps_) + ".pt";
  fs::create_directories(out_dir_ + "/policies");
  fs::copy_file(out_dir_ + "/policy.pt", kept + ".tmp", fs::copy_options::overwrite_existing);
  fs::rename(kept + ".tmp", kept);
}

void Trainer::save_checkpoint(const std::string& path) const {
  std::ostringstream st;
  st.precision(17);
  write_counters(st, TrainerCounters{env_steps_, episodes_, iterations_, updates_});
  st << steps_to_target_ << ' '
     << wall_to_target_ << ' ' << wall() << ' ' << update_seconds_ << ' ' << recent_success_ << ' '
     << recent_return_ << ' ' << recent_aux_success_ << ' ' << recent_aux_return_ << ' ' << cfg_.env_steps << '\n'
     << rng_;
  std::vector<std::pair<std::string, std::string>> sections{
      {"trainer", st.str()}, {"algorithm", algo_->save_state()}, {"metrics", metrics_csv_}, {"stats", stats_csv_}};
  if (cfg_.checkpoint_buffer) {
    std::ostringstream bs;
    buffer_.save(bs);
    sections.emplace_back("buffer", bs.str());
  }
  write_checkpoint(path, sections);
}

void Trainer::load_checkpoint(const std::string& path) {
  auto sections = read_checkpoint(path);
  std::istringstream st(get_section(sections, "trainer", path));
  TrainerCounters c;
  double wall_saved = 0;
  int64_t budget_saved = 0;
  if (!(read_counters(st, c) && st >> steps_to_target_ >> wall_to_target_ >> wall_saved >> update_seconds_ >>
        recent_success_ >> recent_return_ >> recent_aux_success_ >> recent_aux_return_ >> budget_saved >> rng_))
    throw std::runtime_error(path + ": corrupt trainer section");
  (void)budget_saved;
  env_steps_ = c.env_steps;
  episodes_ = c.episodes;
  iterations_ = c.iterations;
  updates_ = c.updates;
  wall_offset_ = wall_saved;
  start_time_ = now_s();
  algo_->load_state(get_section(sections, "algorithm", path));
  metrics_csv_ = get_section(sections, "metrics", path);
  const std::string* stats = find_section(sections, "stats");  // none in checkpoints older than stats.csv
  stats_csv_ = stats ? *stats : std::string();
  const std::string* buffer = find_section(sections, "buffer");
  if (buffer) {
    std::istringstream bs(*buffer);
    buffer_.load(bs);
  } else if (log) {
    log("warning: checkpoint has no replay buffer; resuming with an empty one (not exact)");
  }
  if (!out_dir_.empty()) {
    write_file_atomic(out_dir_ + "/metrics.csv", metrics_csv_);
    if (!stats_csv_.empty()) write_file_atomic(out_dir_ + "/stats.csv", stats_csv_);
  }
  // Fresh actors: their recurrent state is per episode and episodes start at iteration boundaries.
  actor_main_ = algo_->make_actor(PolicyId::Main);
  if (algo_->collects_with_aux()) actor_aux_ = algo_->make_actor(PolicyId::Aux);
}

}  // namespace tgrl
