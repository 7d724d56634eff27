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

    double best_env = 0, best_raw = 0, best_reset_ms = 1e30;
    int64_t drops = 0, total_episodes = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      // The env's step() (observation, reward, checks); resets (10 settling steps each) are
      // timed apart. Each episode's start state and length are recorded, so the raw loop
      // below simulates exactly the same trajectories: the physics work is identical and the
      // ratio measures only what the env adds.
      struct Start {
        std::vector<mjtNum> qpos, qvel, act, warm, mocap_pos, mocap_quat;
        mjtNum time;
        int64_t first, length;
      };
      const mjModel* m = env.hand().model();
      auto snapshot = [&](int64_t first) {
        const mjData* d = env.data();
        return Start{{d->qpos, d->qpos + m->nq}, {d->qvel, d->qvel + m->nv}, {d->act, d->act + m->na},
                     {d->qacc_warmstart, d->qacc_warmstart + m->nv}, {d->mocap_pos, d->mocap_pos + 3 * m->nmocap},
                     {d->mocap_quat, d->mocap_quat + 4 * m->nmocap}, d->time, first, 0};
      };
      std::vector<Start> episodes;
      env.reset(rep);
      episodes.push_back(snapshot(0));
      double step_s = 0, reset_s = 0;
      for (int64_t i = 0; i < steps; ++i) {
        double t0 = now_s();
        StepResult r = env.step(actions[i % actions.size()]);
        step_s += now_s() - t0;
        ++episodes.back().length;
        if (r.terminated) ++drops;
        if ((r.terminated || r.truncated) && i + 1 < steps) {
          t0 = now_s();
          env.reset(rep * 1000003 + i);
          reset_s += now_s() - t0;
          episodes.push_back(snapshot(i + 1));
        }
      }
      best_env = std::max(best_env, steps / step_s);
      if (episodes.size() > 1) best_reset_ms = std::min(best_reset_ms, 1e3 * reset_s / (episodes.size() - 1));
      total_episodes += episodes.size();
      // Raw: the same starts, the same controls (absolute mapping), mj_step x substeps only.
      mjData* d = mj_makeData(m);
      double raw_s = 0;
      for (const Start& e : episodes) {
        std::copy(e.qpos.begin(), e.qpos.end(), d->qpos);
        std::copy(e.qvel.begin(), e.qvel.end(), d->qvel);
        std::copy(e.act.begin(), e.act.end(), d->act);
        std::copy(e.warm.begin(), e.warm.end(), d->qacc_warmstart);
        std::copy(e.mocap_pos.begin(), e.mocap_pos.end(), d->mocap_pos);
        std::copy(e.mocap_quat.begin(), e.mocap_quat.end(), d->mocap_quat);
        d->time = e.time;
        const double t0 = now_s();
        for (int64_t i = e.first; i < e.first + e.length; ++i) {
          const Vec& a = actions[i % actions.size()];
          for (int k = 0; k < m->nu; ++k) {
            const double lo = m->actuator_ctrlrange[2 * k], hi = m->actuator_ctrlrange[2 * k + 1];
            d->ctrl[k] = 0.5 * (lo + hi) + a[k] * 0.5 * (hi - lo);
          }
          for (int s = 0; s < substeps; ++s) mj_step(m, d);
        }
        raw_s += now_s() - t0;
      }
      best_raw = std::max(best_raw, steps / raw_s);
      mj_deleteData(d);
    }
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
    std::printf("ratio env/raw: %.3f\n", best_env / best_raw);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tgrl_bench_env: %s\n", e.what());
    return 1;
  }
  return 0;
}
