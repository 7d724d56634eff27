// Success rate of a configured teacher acting on its own: the `env:` and `teacher:` sections of a
// run config (the other sections are ignored), the teacher's action sampled from its distribution
// (discrete) or its mean (Box), episodes seeded like the trainer's so the numbers are reproducible.
// Used to measure what a sub-optimal teacher knob (e.g. lava_crossing `teacher.slip`) gives.
// With --compare (discrete actions), a second teacher built from the same config plus those
// overrides labels every state the first one visits, and the share of states where the two
// labels' most likely actions agree is printed (e.g. how often the lava-committed mode of the
// commit-at-reset teacher labels the oracle's own action along the oracle's path).
//   tgrl_teacher_eval --config config/lava_crossing/tsl.yaml [--episodes 1000] [--argmax] teacher.slip=0.2
//   tgrl_teacher_eval --config config/lava_crossing/tsl.yaml --argmax --compare teacher.success_rate=0
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>

#include "tgrl_core/config.hpp"
#include "tgrl_core/trainer.hpp"
#include "tgrl_envs/registry.hpp"

using namespace tgrl;

int main(int argc, char** argv) {
  CLI::App app{"success rate of a run config's teacher acting on its own"};
  std::string config;
  int64_t episodes = 1000;
  uint64_t seed_base = 7'000'000;
  bool use_argmax = false;
  std::vector<std::string> overrides, compare;
  app.add_option("--config", config, "YAML run configuration (its env: and teacher: sections)")->required();
  app.add_option("--episodes", episodes, "episodes")->check(CLI::PositiveNumber);
  app.add_option("--seed-base", seed_base, "episode i uses seed seed_base + i");
  app.add_flag("--argmax", use_argmax, "discrete: act with the most likely action instead of sampling");
  app.add_option("--compare", compare,
                 "teacher.key=value overrides (after the positional ones) for a second teacher that labels the first one's "
                 "states; prints how often the two labels' most likely actions agree (discrete)")
      ->expected(1, -1);
  app.add_option("overrides", overrides, "key=value overrides, e.g. teacher.slip=0.2");
  CLI11_PARSE(app, argc, argv);
  try {
    // The config with the positional overrides, then `extra` (--compare's) on top.
    auto load = [&](const std::vector<std::string>& extra) {
      YAML::Node root = load_yaml_file(config);
      for (const auto& o : overrides) apply_override(root, o);
      for (const auto& o : extra) apply_override(root, o);
      return root;
    };
    YAML::Node root = load({});
    ConfigReader top(root, config);
    auto env = envs::make_env(top.child("env"));
    auto teacher = envs::make_teacher(*env, top.child("teacher"));
    if (!teacher) throw std::invalid_argument(config + ": teacher.name is 'none': nothing to evaluate");
    const bool discrete = env->action_spec().discrete();
    std::unique_ptr<Teacher> other;
    if (!compare.empty()) {
      if (!discrete) throw std::invalid_argument("--compare needs a discrete action space");
      for (const auto& o : compare)
        if (o.rfind("teacher.", 0) != 0)
          throw std::invalid_argument("--compare " + o + ": only teacher.* keys (the second teacher labels this env's states)");
      YAML::Node root2 = load(compare);
      ConfigReader top2(root2, config);
      other = envs::make_teacher(*env, top2.child("teacher"));
      if (!other) throw std::invalid_argument("--compare: teacher.name is 'none'");
    }
    int64_t compared = 0, agreed = 0;
    std::mt19937_64 rng(seed_base);
    int64_t successes = 0, steps = 0, timeouts = 0;
    double ret = 0;
    for (int64_t i = 0; i < episodes; ++i) {
      const uint64_t seed = seed_base + static_cast<uint64_t>(i);
      Observation o = env->reset(seed);
      teacher->reset(teacher_seed(seed));
      if (other) other->reset(teacher_seed(seed));
      StepResult r;
      do {
        const ActionDist d = teacher->act(o.teacher);
        if (other) {
          ++compared;
          agreed += argmax(other->act(o.teacher).probs) == argmax(d.probs);
        }
        Vec a;
        if (discrete) {
          const int64_t k = use_argmax ? argmax(d.probs)
                                       : std::discrete_distribution<int64_t>(d.probs.begin(), d.probs.end())(rng);
          a = {static_cast<float>(k)};
        } else {
          a = d.mean;
        }
        r = env->step(a);
        o = r.obs;
        ret += r.reward;
        ++steps;
      } while (!r.terminated && !r.truncated);
      successes += r.success;
      timeouts += !r.success && r.truncated;
    }
    std::printf("episodes %lld  success %.4f  failed_terminal %.4f  failed_time_limit %.4f  mean_return %.2f  mean_length %.2f\n",
                static_cast<long long>(episodes), static_cast<double>(successes) / episodes,
                static_cast<double>(episodes - successes - timeouts) / episodes,
                static_cast<double>(timeouts) / episodes, ret / episodes, static_cast<double>(steps) / episodes);
    if (other) {
      std::string with;
      for (const auto& o : compare) with += (with.empty() ? "" : " ") + o;
      std::printf("compare %s: labels agree (most likely action) in %.4f of %lld visited states\n", with.c_str(),
                  static_cast<double>(agreed) / static_cast<double>(compared), static_cast<long long>(compared));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tgrl_teacher_eval: %s\n", e.what());
    return 1;
  }
}
