// tgrl_eval: evaluates a saved student policy again, on the final evaluation's episodes (or others),
// greedy or sampled, with a per-episode record; the way to look at a run's failures after it ended.
//   tgrl_eval --run runs/lava_s0                              (its run_info.yaml config, its policy.pt)
//   tgrl_eval --run runs/lava_s0 --policy runs/lava_s0/policies/policy_120000.pt --csv ep.csv
//   tgrl_eval --config config/lava_crossing/tgrl.yaml --checkpoint runs/x/checkpoint.tgrl [key=value ...]
// With --run and no other option it repeats the run's final evaluation: the same 100 seeds, greedy
// actions, so its numbers equal final_eval.json's.
#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "run_setup.hpp"
#include "tgrl_core/config.hpp"

namespace {

/// The config of a run's last start in `<dir>/run_info.yaml` (file + overrides + seed, flattened).
YAML::Node run_config(const std::string& dir) {
  const std::string path = dir + "/run_info.yaml";
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + " does not exist (not a run folder?)");
  YAML::Node root = tgrl::load_yaml_file(path);
  const YAML::Node starts = root["starts"];
  if (!starts || !starts.IsSequence() || starts.size() == 0 || !starts[starts.size() - 1]["config"])
    throw std::runtime_error(path + ": no starts[].config (not written by tgrl_train?)");
  return YAML::Clone(starts[starts.size() - 1]["config"]);
}

std::string outcome(const tgrl::Episode& e) {
  return e.success ? "success" : e.terminated ? "terminal" : e.truncated ? "time_limit" : "other";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Evaluate a saved policy on fixed episodes (a run's final evaluation again, or others)"};
  std::string run_dir, config, policy, checkpoint, seeds = "final", csv;
  int64_t episodes = 0;
  bool sample = false;
  std::vector<std::string> overrides;
  auto* run_opt = app.add_option("--run", run_dir, "run folder: its run_info.yaml's config, and its policy.pt unless --policy/--checkpoint");
  auto* cfg_opt = app.add_option("--config", config, "YAML run configuration instead of --run (the policy's env:, algo: and net: settings)");
  run_opt->excludes(cfg_opt);
  auto* pol_opt = app.add_option("--policy", policy, "a policy file written by the run (policy.pt, policies/policy_<env_steps>.pt)");
  auto* ck_opt = app.add_option("--checkpoint", checkpoint, "a checkpoint.tgrl (its whole learning state) instead of a policy file");
  pol_opt->excludes(ck_opt);
  app.add_option("--episodes", episodes, "episodes (default: the config's train.final_eval_episodes)")->check(CLI::PositiveNumber);
  app.add_option("--seeds", seeds, "final (the final evaluation's seeds), eval (the periodic evaluations'), or a number: episode i uses seed N + i")
      ->capture_default_str();
  app.add_flag("--sample", sample, "sample actions as when collecting (epsilon included) instead of greedy ones");
  app.add_option("--csv", csv, "write one row per episode: seed, outcome, return, length, agreement, info, actions");
  app.add_option("overrides", overrides, "key=value overrides of the config, e.g. env.max_steps=450");
  CLI11_PARSE(app, argc, argv);
  try {
    if (run_dir.empty() && config.empty()) throw std::invalid_argument("give --run DIR or --config FILE");
    if (!run_dir.empty() && policy.empty() && checkpoint.empty()) policy = run_dir + "/policy.pt";
    if (policy.empty() && checkpoint.empty()) throw std::invalid_argument("give --policy FILE or --checkpoint FILE");
    uint64_t seed_base = tgrl::kFinalSeedBase;
    if (seeds == "eval") {
      seed_base = tgrl::kEvalSeedBase;
    } else if (seeds != "final") {
      std::size_t used = 0;
      try {
        seed_base = std::stoull(seeds, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != seeds.size()) throw std::invalid_argument("--seeds: '" + seeds + "' is not final, eval or a number");
    }
    YAML::Node root = run_dir.empty() ? tgrl::load_yaml_file(config) : run_config(run_dir);
    const std::string source = run_dir.empty() ? config : run_dir + "/run_info.yaml";
    for (const auto& o : overrides) tgrl::apply_override(root, o);
    tgrl::RunSetup run = tgrl::build_run(root, source, "");  // no output folder: nothing is written
    tgrl::Trainer& t = *run.trainer;
    if (!checkpoint.empty()) {
      t.load_checkpoint(checkpoint);
    } else {
      t.algorithm().load_policy(policy);
    }
    if (episodes == 0) episodes = t.config().final_eval_episodes;
    std::vector<tgrl::EvalEpisode> detail;
    const tgrl::EvalResult ev = t.evaluate(episodes, seed_base, !sample, &detail);
    std::map<std::string, int64_t> outcomes;
    for (const auto& d : detail) ++outcomes[outcome(d.episode)];
    std::printf("episodes %lld  success %.4f  mean_return %.4g  mean_length %.4g  agreement %.4g",
                static_cast<long long>(ev.episodes), ev.success_rate, ev.mean_return, ev.mean_length, ev.agreement);
    for (const auto& kv : ev.info) std::printf("  %s %.4g", kv.first.c_str(), kv.second);
    for (const char* k : {"terminal", "time_limit"}) std::printf("  %s %lld", k, static_cast<long long>(outcomes[k]));
    std::printf("  (%s actions, seeds %llu + i)\n", sample ? "sampled" : "greedy", static_cast<unsigned long long>(seed_base));
    if (!csv.empty()) {
      std::ostringstream os;
      os << "episode,seed,outcome,return,length,agreement";
      const auto& keys = detail.empty() ? std::vector<std::pair<std::string, double>>{} : detail.front().info;
      for (const auto& kv : keys) os << ',' << kv.first;
      os << ",actions\n";  // discrete only (empty for Box actions)
      const tgrl::ActionSpec spec = t.eval_env().action_spec();
      for (size_t i = 0; i < detail.size(); ++i) {
        const auto& d = detail[i];
        os << i << ',' << d.seed << ',' << outcome(d.episode) << ',' << d.episode.total_return() << ','
           << d.episode.length() << ',' << d.agreement;
        for (const auto& kv : d.info) os << ',' << kv.second;
        os << ',';
        if (spec.discrete())  // the action index of each step: digits, or space-separated past 10 actions
          for (size_t k = 0; k < d.episode.actions.size(); ++k)
            os << (spec.n > 10 && k ? " " : "") << static_cast<int>(d.episode.actions[k]);
        os << '\n';
      }
      std::ofstream f(csv);
      if (!(f << os.str())) throw std::runtime_error("cannot write " + csv);
    }
    return 0;
  } catch (const tgrl::ConfigError& e) {
    std::cerr << "config error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tgrl_eval: " << e.what() << std::endl;
    return 1;
  }
}
