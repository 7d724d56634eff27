// tgrl_bench update: milliseconds per TGRL update on synthetic packed batches.
//   tgrl_bench update --batch 32 --lengths 100 --lstm 128 --obs 30 --actions 4 [--algo tgrl] [--iters 50]
// --lengths takes a fixed length (T, the padded shape of the reference PyTorch figure) or
// "tiger_door" for lengths drawn like trained Tiger Door episodes (7..11 steps, with some 100s).
// --continuous: Box(--actions) in [-1, 1] with Gaussian teacher labels (the continuous learner with
// its Shadow Hand network defaults; --lstm still applies); --window W samples windows of W steps.
//   tgrl_bench update --continuous --actions 20 --obs 184 --lengths 100 --window 30 --batch 128
// Prints the figure last: "ms_per_update <value>".
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>

#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/replay_buffer.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tgrl micro-benchmarks"};
  app.require_subcommand(1);
  auto* upd = app.add_subcommand("update", "ms per update of an algorithm on synthetic sequences");
  int64_t batch = 32, lstm = 128, obs = 30, actions = 4, iters = 30, warmup = 3, threads = 1, window = 0;
  bool continuous = false;
  std::string lengths = "100", algo = "tgrl";
  std::vector<int64_t> image;
  upd->add_option("--batch", batch, "sequences per update");
  upd->add_option("--lengths", lengths, "episode length (an integer) or 'tiger_door'");
  upd->add_option("--lstm", lstm, "LSTM size");
  std::vector<int64_t> mlp;
  int64_t obs_embed = 0;
  upd->add_option("--mlp", mlp, "MLP head sizes (default: the algorithm's)");
  upd->add_option("--obs-embed", obs_embed, "observation embedding size (default: the algorithm's)");
  upd->add_option("--obs", obs, "observation size (vector)");
  upd->add_option("--image", image, "C H W (image observations instead of --obs)")->expected(3);
  upd->add_option("--actions", actions, "number of discrete actions (with --continuous: Box dimension)");
  upd->add_flag("--continuous", continuous, "Box actions in [-1, 1] (the continuous learner)");
  upd->add_option("--window", window, "sample windows of this many steps (0: whole episodes)");
  upd->add_option("--algo", algo, "algorithm name");
  upd->add_option("--iters", iters, "timed updates");
  upd->add_option("--threads", threads, "torch intra-op threads");
  CLI11_PARSE(app, argc, argv);

  tgrl::set_compute_threads(static_cast<int>(threads));
  tgrl::ObsSpec os{image.empty() ? std::vector<int64_t>{obs} : image};
  tgrl::ActionSpec as;
  as.n = actions;
  if (continuous) {
    as.kind = tgrl::ActionSpec::Kind::Box;
    as.low.assign(actions, -1.f);
    as.high.assign(actions, 1.f);
  }
  YAML::Node cfg;
  cfg["name"] = algo;
  cfg["net"]["lstm"] = lstm;
  if (!mlp.empty()) cfg["net"]["mlp"] = mlp;
  if (obs_embed > 0) cfg["net"]["obs_embed"] = obs_embed;
  auto a = tgrl::make_algorithm({os, as, 0}, tgrl::ConfigReader(cfg, "bench"));
  tgrl::ReplayConfig rc;
  rc.window = window;
  tgrl::ReplayBuffer buf(os.size(), as.stored_size(), as.dist_size(), rc);
  std::normal_distribution<float> gauss(0, 0.3f);
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<float> u(0, 1);
  auto len = [&]() -> int64_t {
    if (lengths != "tiger_door") return std::stoll(lengths);
    return u(rng) < 0.1 ? 100 : 7 + static_cast<int64_t>(u(rng) * 5);
  };
  int64_t total_len = 0;
  for (int e = 0; e < 200; ++e) {
    tgrl::Episode ep;
    const int64_t L = len();
    total_len += L;
    for (int64_t t = 0; t <= L; ++t) {
      for (int64_t i = 0; i < os.size(); ++i) ep.obs.push_back(u(rng));
      for (int64_t k = 0; k < as.dist_size(); ++k)
        ep.teacher.push_back(continuous ? (k < actions ? std::clamp(gauss(rng), -1.f, 1.f) : 0.3f) : (k == 0 ? 1.f : 0.f));
      if (t < L) {
        if (continuous)
          for (int64_t k = 0; k < actions; ++k) ep.actions.push_back(2 * u(rng) - 1);
        else
          ep.actions.push_back(static_cast<float>(rng() % actions));
        ep.rewards.push_back(-2.f);
      }
    }
    ep.terminated = true;
    ep.policy = e % 2 ? tgrl::PolicyId::Aux : tgrl::PolicyId::Main;
    buf.add(std::move(ep));
  }
  for (int i = 0; i < warmup; ++i) a->update(buf.sample(batch, 0.9, rng));
  double sample_s = 0, update_s = 0;
  for (int i = 0; i < iters; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    auto b = buf.sample(batch, 0.9, rng);
    auto t1 = std::chrono::steady_clock::now();
    a->update(b);
    auto t2 = std::chrono::steady_clock::now();
    sample_s += std::chrono::duration<double>(t1 - t0).count();
    update_s += std::chrono::duration<double>(t2 - t1).count();
  }
  std::cout << "algo " << algo << (continuous ? " continuous" : "") << " batch " << batch << " lengths " << lengths
            << " (mean " << static_cast<double>(total_len) / 200 << ") window " << window << " lstm " << lstm
            << " obs " << os.size() << " actions " << actions << " threads " << threads << "\n";
  std::cout << "sample_ms " << 1000 * sample_s / iters << "\n";
  std::cout << "ms_per_update " << 1000 * update_s / iters << std::endl;
  return 0;
}
