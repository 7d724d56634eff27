// tgrl_bench_mujoco: raw MuJoCo speed of the generated Shadow Hand pen scene: mj_step x
// substeps per control step, with and without the 92 touch sensors, one thread.
//   tgrl_bench_mujoco [--control-steps 2000] [--substeps 20] [--urdf PATH] [--action random|zero]
// Each control step sets ctrl (random in the ctrlrange, fixed seed, or the neutral middle) and
// runs `substeps` mj_step calls; the episode restarts from the "home" keyframe every 100
// control steps (the task's episode length). Prints one line per variant and a summary.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>

#include "tgrl_envs/hand_model.hpp"

namespace {

struct Result {
  double steps_per_s, control_per_s, mean_ncon;
};

Result run(const tgrl::envs::HandModel& hand, int control_steps, int substeps, bool random) {
  const mjModel* m = hand.model();
  mjData* d = mj_makeData(m);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto reset = [&] {
    mj_resetData(m, d);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = hand.home_qpos()[i];
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = hand.home_ctrl()[i];
    mj_forward(m, d);
  };
  reset();
  double ncon = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < control_steps; ++c) {
    if (c % 100 == 0) reset();
    for (int a = 0; a < m->nu; ++a) {
      const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
      d->ctrl[a] = 0.5 * (lo + hi) + (random ? u(rng) : 0.0) * 0.5 * (hi - lo);
    }
    for (int s = 0; s < substeps; ++s) mj_step(m, d);
    ncon += d->ncon;
  }
  const double dt =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  mj_deleteData(d);
  return {control_steps * substeps / dt, control_steps / dt, ncon / control_steps};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Raw mj_step speed of the Shadow Hand pen scene"};
  int control_steps = 2000, substeps = 20;
  std::string urdf, action = "random";
  app.add_option("--control-steps", control_steps, "control steps per variant")
      ->check(CLI::PositiveNumber);
  app.add_option("--substeps", substeps, "mj_step calls per control step")
      ->check(CLI::PositiveNumber);
  app.add_option("--urdf", urdf, "URDF file (default: $TGRL_URDF or the source tree's)");
  app.add_option("--action", action, "random (uniform in the ctrlrange) or zero (neutral)")
      ->check(CLI::IsMember({"random", "zero"}));
  CLI11_PARSE(app, argc, argv);
  try {
    double with_touch = 0, without = 0;
    for (const bool touch : {true, false}) {
      tgrl::envs::HandModelConfig cfg;
      cfg.urdf_path = urdf;
      cfg.touch_sensors = touch;
      const auto hand = tgrl::envs::HandModel::load(cfg);
      run(*hand, 100, substeps, action == "random");  // warm-up
      const Result r = run(*hand, control_steps, substeps, action == "random");
      std::printf("touch %-3s  nsensor %3d  mj_step/s %8.0f  control_steps/s %7.1f  mean_ncon %.1f\n",
                  touch ? "on" : "off", hand->model()->nsensor, r.steps_per_s, r.control_per_s,
                  r.mean_ncon);
      (touch ? with_touch : without) = r.steps_per_s;
    }
    std::printf("touch_cost %.1f%%\n", 100.0 * (1.0 - with_touch / without));
  } catch (const std::exception& e) {
    std::cerr << "tgrl_bench_mujoco: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
