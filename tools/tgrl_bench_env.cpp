// Control steps per second of the hand_pen env (observation, reward, checks included) against
// raw mj_step x substeps on the same compiled model with the same controls. Prints the ratio last.
//   tgrl_bench_env [--steps 5000] [--repeats 3] [key=value env overrides...]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "tgrl_envs/hand_pen.hpp"
#include "tgrl_envs/registry.hpp"

using namespace tgrl;
using namespace tgrl::envs;

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hand_pen env steps/s vs raw mj_step"};
  int64_t steps = 5000;
  int repeats = 3;
  std::vector<std::string> overrides;
  app.add_option("--steps", steps, "control steps per measurement")->check(CLI::PositiveNumber);
  app.add_option("--repeats", repeats, "measurements (the best is reported)")->check(CLI::PositiveNumber);
  int64_t zero_episodes = 0;
  app.add_option("--zero-policy", zero_episodes,
                 "also report the success rate of the zero action (hold the home pose) over this many episodes");
  app.add_option("overrides", overrides, "env.key=value overrides of the hand_pen env section");
  CLI11_PARSE(app, argc, argv);
  try {
    YAML::Node root = YAML::Load("{env: {name: hand_pen}}");
    for (const auto& o : overrides) apply_override(root, o);
    auto env_ptr = make_env(ConfigReader(root["env"], "command line", "env"));
    auto& env = dynamic_cast<HandPen&>(*env_ptr);
    const int na = static_cast<int>(env.action_spec().n);
    const int substeps = env.config().substeps;
    std::mt19937_64 rng(0);
    std::vector<Vec> actions(256, Vec(na));
    for (auto& a : actions)
      for (auto& x : a) x = static_cast<float>((rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0);

    // Each episode runs through the env's step() (observation, reward, checks), then its exact
    // trajectory (same start state, same controls) is replayed with raw mj_step x substeps right
    // after it, so both see the same physics work and the same machine load; resets (10
    // settling steps each) are timed apart.
    const mjModel* m = env.hand().model();
    mjData* raw = mj_makeData(m);
    double best_env = 0, best_raw = 0, best_reset_ms = 1e30;
    std::vector<double> ratios;
    int64_t drops = 0, total_episodes = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      double env_s = 0, raw_s = 0, reset_s = 0;
      int64_t done_steps = 0, resets = 0;
      uint64_t seed = 1000003ULL * rep;
      while (done_steps < steps) {
        double t0 = now_s();
        env.reset(seed++);
        reset_s += now_s() - t0;
        ++resets;
        mj_copyData(raw, m, env.data());  // the episode's start state
        const int64_t first = done_steps;
        t0 = now_s();
        for (;;) {
          StepResult r = env.step(actions[done_steps % actions.size()]);
          ++done_steps;
          if (r.terminated) ++drops;
          if (r.terminated || r.truncated || done_steps >= steps) break;
        }
        env_s += now_s() - t0;
        t0 = now_s();
        for (int64_t i = first; i < done_steps; ++i) {
          const Vec& a = actions[i % actions.size()];
          for (int k = 0; k < m->nu; ++k) {
            const double lo = m->actuator_ctrlrange[2 * k], hi = m->actuator_ctrlrange[2 * k + 1];
            raw->ctrl[k] = 0.5 * (lo + hi) + a[k] * 0.5 * (hi - lo);
          }
          for (int s = 0; s < substeps; ++s) mj_step(m, raw);
        }
        raw_s += now_s() - t0;
      }
      total_episodes += resets;
      best_env = std::max(best_env, done_steps / env_s);
      best_raw = std::max(best_raw, done_steps / raw_s);
      ratios.push_back(raw_s / env_s);
      best_reset_ms = std::min(best_reset_ms, 1e3 * reset_s / resets);
    }
    mj_deleteData(raw);
    std::printf("env        %.0f control steps/s (%d substeps, touch %zu sensors)\n", best_env, substeps,
                env.hand().touch_names().size());
    if (best_reset_ms < 1e30) std::printf("reset      %.2f ms per episode (settling included)\n", best_reset_ms);
    std::printf("episodes   %lld (%lld ended by a drop)\n", static_cast<long long>(total_episodes),
                static_cast<long long>(drops));
    std::printf("raw mj_step x %d: %.0f control steps/s (%.0f mj_step/s)\n", substeps, best_raw, best_raw * substeps);
    if (zero_episodes > 0) {
      int64_t wins = 0, drops0 = 0;
      double final_d = 0;
      for (int64_t e = 0; e < zero_episodes; ++e) {
        env.reset(2000000011ULL + e);
        StepResult r;
        do r = env.step(Vec(na, 0.0f)); while (!r.terminated && !r.truncated);
        wins += r.success;
        drops0 += r.terminated;
        final_d += env.distance();
      }
      std::printf("zero action: success %.3f, drops %.3f, mean final distance %.3f rad over %lld episodes\n",
                  double(wins) / zero_episodes, double(drops0) / zero_episodes, final_d / zero_episodes,
                  static_cast<long long>(zero_episodes));
    }
    std::sort(ratios.begin(), ratios.end());
    std::printf("ratio env/raw: %.3f (median of %d interleaved measurements; min %.3f, max %.3f)\n",
                ratios[ratios.size() / 2], repeats, ratios.front(), ratios.back());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tgrl_bench_env: %s\n", e.what());
    return 1;
  }
  return 0;
}
