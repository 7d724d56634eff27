// tgrl_core tests: dual update, Proposition 3 estimator, replay packing, configs, checkpoints,
// and a seeded smoke training.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "run_setup.hpp"
#include "trainer_probe.hpp"
#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/checkpoint.hpp"
#include "tgrl_core/config.hpp"
#include "tgrl_core/lagrange.hpp"
#include "tgrl_core/replay_buffer.hpp"
#include "tgrl_envs/registry.hpp"

using namespace tgrl;
namespace fs = std::filesystem;

// ---------------------------------------------------------------- value types
TEST(Types, ArgmaxTakesTheFirstLargestAndRejectsEmpty) {
  EXPECT_EQ(argmax(Vec{0.1f, 0.7f, 0.2f}), 1);
  EXPECT_EQ(argmax(Vec{0.4f, 0.2f, 0.4f}), 0) << "a tie goes to the lowest index";
  EXPECT_EQ(argmax(Vec{-3.0f}), 0);
  EXPECT_THROW(argmax(Vec{}), std::invalid_argument);
}

// ---------------------------------------------------------------- Lagrange multiplier
TEST(Lagrange, MainBetterLowersLambdaRaisesCoef) {
  LagrangeMultiplier l({3.0, 9.0, 0.1, 0.0});
  const double c0 = l.coef();
  EXPECT_NEAR(c0, 0.3, 1e-12);
  l.step(+5.0, 1.0);  // J_R(pi) > J_R(pi_R)
  EXPECT_LT(l.lambda(), 9.0);
  EXPECT_GT(l.coef(), c0);
}

TEST(Lagrange, AuxBetterRaisesLambdaLowersCoef) {
  LagrangeMultiplier l({3.0, 9.0, 0.1, 0.0});
  l.step(-5.0, 1.0);
  EXPECT_GT(l.lambda(), 9.0);
  EXPECT_LT(l.coef(), 0.3);
}

TEST(Lagrange, NeverBelowZeroAndCoefBoundedByAlpha) {
  LagrangeMultiplier l({3.0, 0.5, 1.0, 0.0});
  for (int i = 0; i < 100; ++i) l.step(+10.0, 1.0);
  EXPECT_EQ(l.lambda(), 0.0);
  EXPECT_DOUBLE_EQ(l.coef(), 3.0);
}

TEST(Lagrange, NormalizationIsScaleFree) {
  // The same learning signal with rewards x1 and x100: D and the spread scale together.
  LagrangeMultiplier a({3.0, 9.0, 3e-3, 0.99}), b({3.0, 9.0, 3e-3, 0.99});
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.3, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double d = n(rng), s = 2.0 + std::abs(n(rng));
    a.step(d, s);
    b.step(100.0 * d, 100.0 * s);
  }
  EXPECT_NEAR(a.lambda(), b.lambda(), 1e-9);
  EXPECT_NE(a.lambda(), 9.0);
}

TEST(Lagrange, NonFiniteStepIsIgnored) {
  LagrangeMultiplier l;
  l.step(std::nan(""), 1.0);
  l.step(1.0, INFINITY);
  EXPECT_EQ(l.lambda(), 9.0);
}

TEST(Lagrange, SerializeRoundTrip) {
  LagrangeMultiplier a({3.0, 9.0, 0.01, 0.9});
  for (int i = 0; i < 7; ++i) a.step(0.1 * i - 0.2, 1.0 + i);
  LagrangeMultiplier b({3.0, 9.0, 0.01, 0.9});
  b.deserialize(a.serialize());
  a.step(0.3, 2.0);
  b.step(0.3, 2.0);
  EXPECT_EQ(a.lambda(), b.lambda());
}

// ---------------------------------------------------------------- Proposition 3
// A small episodic tabular MDP: 4 states, 2 actions, random transitions, terminal state 3,
// horizon H. Q^pi and Q^piR are computed exactly (time-dependent, finite horizon), the
// behaviour distribution rho(s,a,t) exactly by forward propagation.
namespace {
struct Mdp {
  static constexpr int S = 4, A = 2, H = 12;
  double P[S][A][S];
  double R[S][A];
  double p0[S] = {1, 0, 0, 0};
};
using Policy = std::vector<std::array<double, 2>>;  // per state
// Q[t][s][a] for a finite horizon
std::vector<std::array<std::array<double, 2>, 4>> q_values(const Mdp& m, const Policy& pi, double g) {
  std::vector<std::array<std::array<double, 2>, 4>> Q(Mdp::H + 1);
  for (auto& qs : Q)
    for (auto& q : qs) q = {0, 0};
  for (int t = Mdp::H - 1; t >= 0; --t)
    for (int s = 0; s < 3; ++s)
      for (int a = 0; a < 2; ++a) {
        double v = m.R[s][a];
        for (int s2 = 0; s2 < 3; ++s2) {
          double vn = pi[s2][0] * Q[t + 1][s2][0] + pi[s2][1] * Q[t + 1][s2][1];
          v += g * m.P[s][a][s2] * vn;
        }
        Q[t][s][a] = v;
      }
  return Q;
}
double value(const Mdp& m, const Policy& pi, double g) {
  auto Q = q_values(m, pi, g);
  double j = 0;
  for (int s = 0; s < 4; ++s) j += m.p0[s] * (pi[s][0] * Q[0][s][0] + pi[s][1] * Q[0][s][1]);
  return j;
}
}  // namespace

TEST(PerformanceDifference, MatchesExactValueOnTabularMdp) {
  Mdp m;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int s = 0; s < 4; ++s)
    for (int a = 0; a < 2; ++a) {
      double tot = 0;
      for (int s2 = 0; s2 < 4; ++s2) tot += (m.P[s][a][s2] = u(rng) + (s2 == 3 ? 0.3 : 0));
      for (int s2 = 0; s2 < 4; ++s2) m.P[s][a][s2] /= tot;
      m.R[s][a] = 4 * u(rng) - 2;
    }
  const double g = 0.9;
  Policy pi{{0.8, 0.2}, {0.3, 0.7}, {0.6, 0.4}, {0.5, 0.5}};
  Policy pr{{0.2, 0.8}, {0.9, 0.1}, {0.5, 0.5}, {0.5, 0.5}};
  Policy beh{{0.5, 0.5}, {0.6, 0.4}, {0.3, 0.7}, {0.5, 0.5}};
  const double exact = value(m, pi, g) - value(m, pr, g);
  auto Qpi = q_values(m, pi, g), Qpr = q_values(m, pr, g);
  // Every (s, a, t) tuple weighted by its probability under the behaviour policy: the
  // expectation of the replay estimator with weight = 1 per episode.
  std::vector<float> w, gt, qm, pm, qa, pa;
  std::vector<int64_t> act;
  // One (s, a, t) tuple with estimator weight `weight`.
  auto push = [&](double weight, int t, int s, int a) {
    w.push_back(static_cast<float>(weight));
    gt.push_back(static_cast<float>(std::pow(g, t)));
    act.push_back(a);
    for (int k = 0; k < 2; ++k) {
      qm.push_back(static_cast<float>(Qpi[t][s][k]));
      qa.push_back(static_cast<float>(Qpr[t][s][k]));
      pm.push_back(static_cast<float>(pi[s][k]));
      pa.push_back(static_cast<float>(pr[s][k]));
    }
  };
  std::array<double, 4> d{1, 0, 0, 0};
  for (int t = 0; t < Mdp::H; ++t) {
    std::array<double, 4> nd{0, 0, 0, 0};
    for (int s = 0; s < 3; ++s)
      for (int a = 0; a < 2; ++a) {
        const double pr_sa = d[s] * beh[s][a];
        if (pr_sa <= 0) continue;
        push(pr_sa, t, s, a);
        for (int s2 = 0; s2 < 4; ++s2) nd[s2] += pr_sa * m.P[s][a][s2];
      }
    d = nd;
  }
  const double est = performance_difference(static_cast<int64_t>(w.size()), 2, w.data(), gt.data(), act.data(),
                                            qm.data(), pm.data(), qa.data(), pa.data());
  ASSERT_GT(std::abs(exact), 0.05);  // a non-trivial difference
  EXPECT_NEAR(est, exact, 1e-4 * std::max(1.0, std::abs(exact)));  // float rounding only

  // Monte-Carlo version: uniform sampling of behaviour episodes, weight 1/B per step.
  const int B = 20000;
  w.clear(), gt.clear(), qm.clear(), pm.clear(), qa.clear(), pa.clear(), act.clear();
  for (int e = 0; e < B; ++e) {
    int s = 0;
    for (int t = 0; t < Mdp::H && s != 3; ++t) {
      const int a = u(rng) < beh[s][0] ? 0 : 1;
      push(1.0 / B, t, s, a);
      double x = u(rng), acc = 0;
      int s2 = 0;
      for (; s2 < 3; ++s2)
        if ((acc += m.P[s][a][s2]) > x) break;
      s = s2;
    }
  }
  const double mc = performance_difference(static_cast<int64_t>(w.size()), 2, w.data(), gt.data(), act.data(),
                                           qm.data(), pm.data(), qa.data(), pa.data());
  EXPECT_NEAR(mc, exact, 0.05 * std::abs(exact) + 0.02);  // sampling tolerance (20k episodes)
}

// ---------------------------------------------------------------- replay buffer
namespace {
Episode make_episode(int64_t L, float tag, bool terminated, int64_t obs = 2, int64_t K = 3) {
  Episode e;
  for (int64_t t = 0; t <= L; ++t) {
    for (int64_t i = 0; i < obs; ++i) e.obs.push_back(tag * 1000 + static_cast<float>(t));
    for (int64_t k = 0; k < K; ++k) e.teacher.push_back(k == t % K ? 1.f : 0.f);
    if (t < L) {
      e.actions.push_back(static_cast<float>(t % K));
      e.rewards.push_back(tag + static_cast<float>(t));
    }
  }
  e.terminated = terminated;
  e.truncated = !terminated;
  return e;
}
}  // namespace

TEST(ReplayBuffer, PacksLongestFirstWithoutPadding) {
  ReplayBuffer buf(2, 1, 3, {});
  buf.add(make_episode(2, 1, true));
  buf.add(make_episode(4, 2, false));
  SequenceBatch b = buf.pack({{0, 0, 2}, {1, 0, 4}}, 0.5, {0.5, 0.5});
  // positions: 3 + 5 = 8, transitions 2 + 4 = 6: nothing padded
  EXPECT_EQ(b.num_positions(), 8);
  EXPECT_EQ(b.num_transitions(), 6);
  EXPECT_EQ(b.batch_sizes, (std::vector<int64_t>{2, 2, 2, 1, 1}));
  // packed time-major, the longer episode (tag 2) first at each step
  EXPECT_EQ(b.obs[0], 2000.f);
  EXPECT_EQ(b.obs[2], 1000.f);
  EXPECT_EQ(b.obs[2 * 2], 2001.f);  // step 1 of the longer episode
  EXPECT_EQ(b.obs[4 * 2], 2002.f);
  // next of each transition is the same episode one step later
  for (int64_t i = 0; i < b.num_transitions(); ++i) EXPECT_EQ(b.obs[b.next[i] * 2], b.obs[b.cur[i] * 2] + 1);
  // done only on the terminated episode's last step; gamma^t; prev actions zero at t = 0
  double dones = 0;
  for (int64_t i = 0; i < b.num_transitions(); ++i) {
    dones += b.done[i];
    const float t = b.obs[b.cur[i] * 2] - (b.obs[b.cur[i] * 2] >= 2000 ? 2000 : 1000);
    EXPECT_FLOAT_EQ(b.gamma_t[i], std::pow(0.5f, t));
    if (b.done[i] == 1.f) EXPECT_EQ(b.obs[b.cur[i] * 2], 1001.f);
  }
  EXPECT_EQ(dones, 1);
  EXPECT_EQ(b.has_prev[0], 0.f);
  EXPECT_EQ(b.has_prev[1], 0.f);
  EXPECT_EQ(b.has_prev[2], 1.f);
}

TEST(ReplayBuffer, WindowsKeepPreviousActionAndTrueTimestep) {
  ReplayBuffer buf(2, 1, 3, {1000, 3});
  buf.add(make_episode(10, 1, true));
  std::mt19937_64 rng(1);
  for (int r = 0; r < 20; ++r) {
    SequenceBatch b = buf.sample(4, 0.9, rng);
    for (int64_t i = 0; i < b.num_transitions(); ++i) {
      const float t = b.obs[b.cur[i] * 2] - 1000;
      EXPECT_NEAR(b.gamma_t[i], std::pow(0.9, t), 1e-5);
      if (t > 0) {
        EXPECT_EQ(b.has_prev[b.cur[i]], 1.f);
        EXPECT_EQ(b.prev_action[b.cur[i]], static_cast<float>((static_cast<int>(t) - 1) % 3));
      }
    }
    for (int64_t k = 0; k < static_cast<int64_t>(b.batch_sizes.size()); ++k) EXPECT_LE(k, 3);
  }
}

namespace {
// A buffer of 10-step windows over a 100-step episode (tag 1) and a short one (tag 2).
ReplayBuffer long_and_short(bool per_episode, int64_t short_length) {
  ReplayConfig cfg;
  cfg.window = 10;
  cfg.window_per_episode = per_episode;
  ReplayBuffer buf(2, 1, 3, cfg);
  buf.add(make_episode(100, 1, false));
  buf.add(make_episode(short_length, 2, true));
  return buf;
}
}  // namespace

TEST(ReplayBuffer, PerEpisodeWindowsWeighShortEpisodesEqually) {
  ReplayBuffer buf = long_and_short(true, 5);
  std::mt19937_64 rng(2);
  int64_t short_seqs = 0, seqs = 0;
  double weight_sum = 0;
  for (int r = 0; r < 200; ++r) {
    SequenceBatch b = buf.sample(8, 0.9, rng);
    for (int64_t i = 0; i < b.num_transitions(); ++i) weight_sum += b.weight[i];
    for (int64_t p = 0; p < b.batch_sizes[0]; ++p) short_seqs += b.obs[p * 2] >= 2000, ++seqs;
    EXPECT_LE(static_cast<int64_t>(b.batch_sizes.size()), 11);  // at most 10 steps + next obs
  }
  EXPECT_NEAR(static_cast<double>(short_seqs) / seqs, 0.5, 0.06);
  // sum_i w_i * 1 is an unbiased estimate of the mean episode length, (100 + 5) / 2
  // (standard error over 1600 draws: 47.5 / 40 = 1.2)
  EXPECT_NEAR(weight_sum / 200, 52.5, 4.0);
}

// Proposition 3 sums w_i gamma^t_i (A_aux - A_main) over the batch, so the weights must make
// sum_i w_i x_i unbiased for E_episode[sum_t x_t] for a per-step x that varies with t, in particular
// one concentrated on the first steps, where windows rarely reach. With one weight per window (the
// weighting before this test) the estimate for step 0 came out 0.12 (windows over steps) and 0.54
// (windows per episode) instead of 1 (a Python simulation of that weighting, 4000 draws).
TEST(ReplayBuffer, WindowWeightsAreUnbiasedForEveryStep) {
  for (bool per_episode : {false, true}) {
    ReplayBuffer buf = long_and_short(per_episode, 7);
    std::mt19937_64 rng(3);
    const int draws = 4000;
    double first = 0, late = 0, index = 0;
    for (int r = 0; r < draws; ++r) {
      SequenceBatch b = buf.sample(8, 0.9, rng);
      for (int64_t i = 0; i < b.num_transitions(); ++i) {
        const float o = b.obs[b.cur[i] * 2];
        const double t = o >= 2000 ? o - 2000 : o - 1000;
        first += b.weight[i] * (t == 0);
        late += b.weight[i] * (t == 50);
        index += b.weight[i] * t;
      }
    }
    SCOPED_TRACE(per_episode ? "windows per episode" : "windows over steps");
    // Per episode: step 0 occurs once in each episode, step 50 in one of the two, and
    // sum_t t = (4950 + 21) / 2 on average.
    EXPECT_NEAR(first / draws, 1.0, 0.15);
    EXPECT_NEAR(late / draws, 0.5, 0.1);
    EXPECT_NEAR(index / draws / 2485.5, 1.0, 0.05);
  }
}

TEST(ReplayBuffer, RefusesMalformedEpisodesAndEvictsOldest) {
  ReplayBuffer buf(2, 1, 3, {10, 0});
  Episode bad = make_episode(3, 1, true);
  bad.obs.pop_back();
  EXPECT_THROW(buf.add(bad), InvalidInput);
  Episode nan = make_episode(3, 1, true);
  nan.rewards[1] = std::nanf("");
  EXPECT_THROW(buf.add(nan), InvalidInput);
  EXPECT_EQ(buf.num_episodes(), 0);
  for (int i = 0; i < 5; ++i) buf.add(make_episode(4, static_cast<float>(i), true));
  EXPECT_LE(buf.num_steps(), 10);
  EXPECT_EQ(buf.episodes().back().obs[0], 4000.f);
}

TEST(ReplayBuffer, SaveLoadRoundTrip) {
  ReplayBuffer a(2, 1, 3, {}), b(2, 1, 3, {});
  a.add(make_episode(3, 1, true));
  a.add(make_episode(5, 2, false));
  std::stringstream ss;
  a.save(ss);
  b.load(ss);
  ASSERT_EQ(b.num_episodes(), 2);
  EXPECT_EQ(b.episodes()[1].obs, a.episodes()[1].obs);
  EXPECT_EQ(b.episodes()[1].truncated, true);
}

namespace {
// obs = [goal, achieved, goal again]; achieved = the step index, goal = 10; reward =
// -|achieved' - goal| - 5 (the -5 stands for a goal-independent term such as a drop penalty).
GoalSpace toy_goals() {
  GoalSpace g;
  g.goal_offsets = {0, 2};
  g.achieved_offset = 1;
  g.size = 1;
  g.reward = [](const float* a, const float* goal) { return -std::abs(static_cast<double>(*a) - *goal); };
  return g;
}
Episode goal_episode(int64_t L) {
  Episode e;
  for (int64_t t = 0; t <= L; ++t) {
    e.obs.insert(e.obs.end(), {10.f, static_cast<float>(t), 10.f});
    e.teacher.insert(e.teacher.end(), {1.f, 0.f, 0.f});
    if (t < L) {
      e.actions.push_back(0.f);
      e.rewards.push_back(-std::abs(static_cast<float>(t + 1) - 10.f) - 5.f);
    }
  }
  e.truncated = true;
  return e;
}
}  // namespace

TEST(ReplayBuffer, HindsightRelabelsGoalsAndRewardsFromALaterStep) {
  ReplayConfig cfg;
  cfg.window = 3;
  cfg.her_ratio = 1.0;
  cfg.goals = toy_goals();
  ReplayBuffer buf(3, 1, 3, cfg);
  buf.add(goal_episode(8));
  std::mt19937_64 rng(3);
  std::set<float> goals_seen;
  for (int r = 0; r < 50; ++r) {
    SequenceBatch b = buf.sample(4, 0.9, rng);
    for (int64_t i = 0; i < b.num_transitions(); ++i) {
      const float* o = &b.obs[b.cur[i] * 3];
      const float* n = &b.obs[b.next[i] * 3];
      const float g = o[0];
      EXPECT_EQ(o[2], g);  // every copy of the goal is replaced
      EXPECT_EQ(n[0], g);  // the same goal along the sequence
      EXPECT_GE(g, 1.f);
      EXPECT_LE(g, 8.f);  // achieved at a step of this episode
      EXPECT_FLOAT_EQ(b.reward[i], -std::abs(n[1] - g) - 5.f);
      goals_seen.insert(g);
    }
  }
  EXPECT_EQ(goals_seen.size(), 8u);  // every later step is drawn

  // A window's goal comes from after its first step: a window starting at step s gets g >= s + 1.
  std::vector<std::array<int64_t, 3>> seqs{{0, 5, 3}};
  SequenceBatch fixed = buf.pack(seqs, 0.9, {1.0}, {6});
  EXPECT_EQ(fixed.obs[0], 6.f);
  EXPECT_FLOAT_EQ(fixed.reward[0], -std::abs(6.f - 6.f) - 5.f);  // step 5 -> achieved 6 = the goal
  EXPECT_THROW(buf.pack(seqs, 0.9, {1.0}, {9}), std::out_of_range);
}

TEST(ReplayBuffer, HindsightOffKeepsStoredGoalsAndRatioIsRespected) {
  ReplayConfig off;
  off.window = 3;
  ReplayBuffer plain(3, 1, 3, off);
  plain.add(goal_episode(8));
  ReplayConfig half = off;
  half.her_ratio = 0.5;
  half.goals = toy_goals();
  ReplayBuffer her(3, 1, 3, half);
  her.add(goal_episode(8));
  std::mt19937_64 rng(4);
  int64_t relabelled = 0, sequences = 0;
  for (int r = 0; r < 200; ++r) {
    SequenceBatch a = plain.sample(4, 0.9, rng);
    for (int64_t p = 0; p < a.num_positions(); ++p) EXPECT_EQ(a.obs[p * 3], 10.f);
    SequenceBatch b = her.sample(4, 0.9, rng);
    for (int64_t p = 0; p < b.batch_sizes[0]; ++p) relabelled += b.obs[p * 3] != 10.f, ++sequences;
  }
  // Goal 10 is never achieved in this episode (achieved <= 8), so a changed goal = relabelled.
  EXPECT_NEAR(static_cast<double>(relabelled) / sequences, 0.5, 0.06);

  ReplayConfig bad = half;
  bad.goals = {};
  EXPECT_THROW(ReplayBuffer(3, 1, 3, bad), std::invalid_argument);
  bad.goals = toy_goals();
  bad.goals.goal_offsets = {0, 3};  // outside a 3-value observation
  EXPECT_THROW(ReplayBuffer(3, 1, 3, bad), std::invalid_argument);
}

// ---------------------------------------------------------------- configs
namespace {
std::string write_tmp(const std::string& name, const std::string& text) {
  const auto p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
const char* kTinyRun = R"(seed: 3
env: {name: tiger_door, obs: vector}
teacher: {name: oracle}
algo: {name: tgrl, net: {lstm: 16, mlp: [16]}}
train: {env_steps: 400, episodes_per_iter: 4, updates_per_iter: 3, batch: 4, start_episodes: 2,
        eval_every: 2, eval_episodes: 2, final_eval_episodes: 2, checkpoint_every: 2}
)";
std::string empty_tmp_dir(const std::string& name) {  // a path under the temp folder, removed if it exists
  const auto d = (fs::temp_directory_path() / name).string();
  fs::remove_all(d);
  return d;
}
double iteration_stat(const Trainer& t, const std::string& key) {  // NaN if the last iteration has none
  for (auto& kv : t.iteration_stats())
    if (kv.first == key) return kv.second;
  return std::nan("");
}
void collect_drop_lines(Trainer& t, std::vector<std::string>& lines) {  // the trainer's "dropped ..." log lines
  t.log = [&lines](const std::string& line) {
    if (line.rfind("dropped", 0) == 0) lines.push_back(line);
  };
}
std::string slurp(const std::string& path) {  // a whole file, byte for byte
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
std::string error_of(const std::string& yaml, const std::vector<std::string>& ov = {}) {
  const auto path = write_tmp("tgrl_cfg_test.yaml", yaml);
  try {
    build_run_from_file(path, ov, "", nullptr);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, RefusesUnknownKeyWithFileAndLine) {
  const std::string e = error_of(std::string(kTinyRun) + "bogus: 1\n");
  EXPECT_NE(e.find("tgrl_cfg_test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'bogus'"), std::string::npos) << e;
  EXPECT_NE(e.find("line 7"), std::string::npos) << e;
}

TEST(Config, RefusesUnknownNestedKeyWrongTypeAndRange) {
  EXPECT_NE(error_of(kTinyRun, {"algo.alhpa=3"}).find("algo.alhpa"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"algo.alpha=abc"}).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"algo.gamma=1.5"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"train.batch=2.5"}).find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"algo.name=nope"}).find("unknown algorithm 'nope'"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"algo.net.mlp=7"}).find("list"), std::string::npos);
  EXPECT_NE(error_of(kTinyRun, {"algo.estimator=magic"}).find("not one of"), std::string::npos);
  EXPECT_EQ(error_of(kTinyRun, {"algo.alpha=2"}), "");
  EXPECT_NE(error_of(kTinyRun, {"train.her_ratio=1.5"}).find("out of range"), std::string::npos);
}

TEST(Config, EstimateEpisodesOnlyWithTheGreedyEstimator) {
  const std::string e = error_of(kTinyRun, {"algo.estimate_episodes=4"});
  EXPECT_NE(e.find("estimate_episodes"), std::string::npos) << e;
  EXPECT_NE(e.find("greedy"), std::string::npos) << e;
  EXPECT_EQ(error_of(kTinyRun, {"algo.estimator=greedy", "algo.estimate_episodes=4"}), "");
  EXPECT_NE(error_of(kTinyRun, {"algo.estimator=greedy", "algo.estimate_episodes=0"}), "");
}

// The greedy estimator (estimator: greedy): D from deterministic rollouts of pi and pi_R on shared
// seeds, made by the trainer after the updates; the dual step's direction is the paper's, and a
// resumed run draws the same rollouts.
TEST(GreedyEstimator, DirectionAndNoStepWithoutReturns) {
  ObsSpec os{{4}};
  ActionSpec as;
  as.n = 4;
  auto make = [&] {
    YAML::Node cfg = YAML::Load("{name: tgrl, estimator: greedy, estimate_episodes: 2, mu: 0.1, "
                                "lambda_step: iteration, net: {lstm: 8, mlp: [8]}}");
    return make_algorithm({os, as, 0}, ConfigReader(cfg, "greedy"));
  };
  auto up = make(), down = make(), idle = make();
  EXPECT_EQ(up->estimate_episodes(), 2);
  up->set_estimate_returns({1.0, 0.0}, {-4.0, -3.0});  // pi better: lambda down, c up
  up->end_iteration({});
  EXPECT_LT(up->lambda(), 9.0);
  EXPECT_GT(up->coef(), 0.3);
  down->set_estimate_returns({-4.0, -3.0}, {1.0, 0.0});
  down->end_iteration({});
  EXPECT_GT(down->lambda(), 9.0);
  idle->end_iteration({});  // no rollouts handed over: no step
  EXPECT_EQ(idle->lambda(), 9.0);
  // the returns are used once
  const double l = up->lambda();
  up->end_iteration({});
  EXPECT_EQ(up->lambda(), l);
  // other learners and estimators ask for no rollouts
  YAML::Node buf = YAML::Load("{name: tgrl, net: {lstm: 8, mlp: [8]}}"), fx = YAML::Load("{name: fixed, net: {lstm: 8}}");
  EXPECT_EQ(make_algorithm({os, as, 0}, ConfigReader(buf, "b"))->estimate_episodes(), 0);
  EXPECT_EQ(make_algorithm({os, as, 0}, ConfigReader(fx, "f"))->estimate_episodes(), 0);
}

TEST(GreedyEstimator, TrainerRollsOutBothPoliciesAndResumesExactly) {
  const auto path = write_tmp("tgrl_greedy.yaml", kTinyRun);
  const auto dir_a = empty_tmp_dir("tgrl_greedy_a");
  const auto dir_b = empty_tmp_dir("tgrl_greedy_b");
  // Lava Crossing: untrained greedy policies already differ there (lava or the time limit).
  const std::vector<std::string> ov{"env.name=lava_crossing", "train.env_steps=100000", "algo.estimator=greedy",
                                    "algo.estimate_episodes=3", "algo.mu=0.05"};
  auto a = build_run_from_file(path, ov, dir_a, nullptr);
  a.trainer->log = nullptr;
  for (int i = 0; i < 2; ++i) a.trainer->iterate();
  const int64_t steps_at_2 = a.trainer->env_steps();
  fs::create_directories(dir_b);
  fs::copy_file(a.trainer->checkpoint_path(), dir_b + "/checkpoint.tgrl");
  auto stat = [&](const std::string& key) { return iteration_stat(*a.trainer, key); };
  // 3 seeds x 2 policies, each at least one step; not counted in the training env steps
  EXPECT_GE(stat("estimate_env_steps"), 6.0);
  bool differed = false;
  for (int i = 0; i < 4; ++i) {
    const double before = a.trainer->algorithm().lambda();
    a.trainer->iterate();
    const double dm = stat("estimate_return_main") - stat("estimate_return_aux");
    ASSERT_TRUE(std::isfinite(dm));
    // lambda moves exactly when the rollouts' returns differ, against the winner
    if (dm > 0) EXPECT_LT(a.trainer->algorithm().lambda(), before);
    if (dm < 0) EXPECT_GT(a.trainer->algorithm().lambda(), before);
    if (dm == 0) EXPECT_EQ(a.trainer->algorithm().lambda(), before);
    differed = differed || dm != 0;
  }
  EXPECT_TRUE(differed) << "the test's seed gives tied rollouts; pick one where they differ";
  auto b = build_run_from_file(path, ov, dir_b, nullptr);
  b.trainer->log = nullptr;
  b.trainer->load_checkpoint(b.trainer->checkpoint_path());
  EXPECT_EQ(b.trainer->env_steps(), steps_at_2);
  for (int i = 0; i < 4; ++i) b.trainer->iterate();
  EXPECT_EQ(a.trainer->env_steps(), b.trainer->env_steps());
  EXPECT_EQ(a.trainer->algorithm().lambda(), b.trainer->algorithm().lambda());
  EXPECT_EQ(probe(*a.trainer, 100), probe(*b.trainer, 100));
}

TEST(Config, HindsightNeedsAGoalSpace) {
  const auto path = write_tmp("tgrl_her.yaml", kTinyRun);
  try {
    build_run_from_file(path, {"train.her_ratio=0.8"}, "", nullptr);
    ADD_FAILURE() << "tiger_door has no goal space; her_ratio must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("her_ratio"), std::string::npos) << e.what();
  }
}

TEST(Config, ParseErrorNamesFileAndLine) {
  const auto path = write_tmp("tgrl_bad.yaml", "seed: 1\nenv: [unclosed\n");
  try {
    load_yaml_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tgrl_bad.yaml:"), std::string::npos) << e.what();
  }
}

TEST(Config, ShippedConfigsAreValid) {
  // Every config/<env>/<name>.yaml builds a run (env, teacher incl. shipped weights, algorithm).
  int n = 0;
  for (const auto& env_dir : fs::directory_iterator(std::string(TGRL_SOURCE_DIR) + "/config")) {
    if (!env_dir.is_directory()) continue;
    if (env_dir.path().filename() == "reproduce") continue;  // suite files (scripts/reproduce), not runs
    for (const auto& f : fs::directory_iterator(env_dir.path())) {
      if (f.path().extension() != ".yaml") continue;
      ++n;
      try {
        build_run_from_file(f.path().string(), {}, "", nullptr);
      } catch (const std::exception& e) {
        ADD_FAILURE() << f.path() << ": " << e.what();
      }
    }
  }
  EXPECT_GE(n, 25);  // tiger_door, lava_crossing, memory: 7 methods each; hand_pen: teacher, tgrl, tsl, rl
}

// ---------------------------------------------------------------- checkpoints
TEST(Checkpoint, CorruptFileIsRefused) {
  const auto p = (fs::temp_directory_path() / "tgrl_ck_test.tgrl").string();
  write_checkpoint(p, {{"a", "hello"}, {"b", std::string(100, 'x')}});
  auto s = read_checkpoint(p);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].second, "hello");
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-3, std::ios::end);
    f.put('y');
  }
  EXPECT_THROW(read_checkpoint(p), std::runtime_error);
}

TEST(Checkpoint, SectionsAndCounters) {
  const Sections s{{"trainer", "x"}, {"algorithm", "y"}};
  ASSERT_NE(find_section(s, "algorithm"), nullptr);
  EXPECT_EQ(*find_section(s, "algorithm"), "y");
  EXPECT_EQ(find_section(s, "buffer"), nullptr);
  EXPECT_EQ(get_section(s, "trainer", "f.tgrl"), "x");
  try {
    get_section(s, "buffer", "f.tgrl");
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "f.tgrl: checkpoint has no 'buffer' section");
  }
  // The counters round-trip, and what follows them in the section is left for the caller.
  std::ostringstream os;
  write_counters(os, TrainerCounters{950711, 9750, 975, 487000});
  os << 1.5;
  EXPECT_EQ(os.str(), "950711 9750 975 487000 1.5");
  std::istringstream is(os.str());
  TrainerCounters c;
  ASSERT_TRUE(read_counters(is, c));
  EXPECT_EQ(c.env_steps, 950711);
  EXPECT_EQ(c.episodes, 9750);
  EXPECT_EQ(c.iterations, 975);
  EXPECT_EQ(c.updates, 487000);
  double rest = 0;
  EXPECT_TRUE(is >> rest);
  EXPECT_EQ(rest, 1.5);
  std::istringstream bad("12 13 x 14");
  EXPECT_FALSE(read_counters(bad, c));
}


TEST(Checkpoint, ResumeContinuesExactly) {
  const auto path = write_tmp("tgrl_resume.yaml", kTinyRun);
  const auto dir_a = empty_tmp_dir("tgrl_resume_a");
  const auto dir_b = empty_tmp_dir("tgrl_resume_b");
  // Uninterrupted: 4 iterations (checkpoint written after iteration 2).
  // A budget that the 4 iterations cannot use up (else iterations 3-4 would do nothing and the
  // comparison below would pass trivially).
  const std::vector<std::string> budget{"train.env_steps=100000"};
  auto a = build_run_from_file(path, budget, dir_a, nullptr);
  a.trainer->log = nullptr;
  a.trainer->iterate();
  EXPECT_FALSE(fs::exists(dir_a + "/policy.pt"));  // no checkpoint yet (checkpoint_every: 2)
  a.trainer->iterate();
  // the checkpoint writes the deployable policy next to it, atomically (no temporary left)
  EXPECT_TRUE(a.trainer->checkpointed());
  ASSERT_TRUE(fs::exists(dir_a + "/policy.pt"));
  EXPECT_GT(fs::file_size(dir_a + "/policy.pt"), 0u);
  EXPECT_FALSE(fs::exists(dir_a + "/policy.pt.tmp"));
  const int64_t steps_at_2 = a.trainer->env_steps();
  fs::create_directories(dir_b);
  fs::copy_file(a.trainer->checkpoint_path(), dir_b + "/checkpoint.tgrl");
  for (int i = 0; i < 2; ++i) a.trainer->iterate();
  // Interrupted: a fresh process state resumes from the iteration-2 checkpoint.
  auto b = build_run_from_file(path, budget, dir_b, nullptr);
  b.trainer->log = nullptr;
  b.trainer->load_checkpoint(b.trainer->checkpoint_path());
  EXPECT_EQ(b.trainer->iterations(), 2);
  for (int i = 0; i < 2; ++i) b.trainer->iterate();
  EXPECT_EQ(a.trainer->iterations(), 4);
  EXPECT_GT(a.trainer->env_steps(), steps_at_2);  // iterations 3-4 collected and updated
  EXPECT_EQ(a.trainer->env_steps(), b.trainer->env_steps());
  EXPECT_EQ(a.trainer->updates(), b.trainer->updates());
  EXPECT_EQ(a.trainer->algorithm().lambda(), b.trainer->algorithm().lambda());
  EXPECT_EQ(probe(*a.trainer), probe(*b.trainer));  // bitwise equal networks
  // stats.csv: every update statistic, averaged over the iteration, at each metrics row (2 and 4);
  // the resumed run has the same file (its first row came back from the checkpoint).
  const std::string stats_a = slurp(dir_a + "/stats.csv");
  EXPECT_EQ(stats_a.rfind("env_steps,updates,key,value\n", 0), 0u) << stats_a;
  EXPECT_NE(stats_a.find(",6,q_gap,"), std::string::npos) << stats_a;   // iteration 2: updates 4-6
  EXPECT_NE(stats_a.find(",12,loss_q,"), std::string::npos) << stats_a;  // iteration 4
  EXPECT_EQ(stats_a, slurp(dir_b + "/stats.csv"));
  ASSERT_FALSE(a.trainer->iteration_stats().empty());
  for (auto& kv : a.trainer->iteration_stats()) EXPECT_TRUE(std::isfinite(kv.second)) << kv.first;
  // and a run that is not resumed differs (the probe is sensitive)
  auto c = build_run_from_file(path, {"seed=4", "train.env_steps=100000"}, "", nullptr);
  c.trainer->log = nullptr;
  for (int i = 0; i < 4; ++i) c.trainer->iterate();
  EXPECT_NE(probe(*a.trainer), probe(*c.trainer));
}

TEST(Checkpoint, KeepPoliciesKeepsEachCheckpointsPolicyByEnvStep) {
  const auto path = write_tmp("tgrl_keep.yaml", kTinyRun);
  const auto dir = empty_tmp_dir("tgrl_keep_policies");
  const auto plain = empty_tmp_dir("tgrl_keep_policies_off");
  auto a = build_run_from_file(path, {"train.env_steps=100000", "train.keep_policies=true"}, dir, nullptr);
  a.trainer->log = nullptr;
  std::vector<int64_t> steps;
  std::vector<std::string> kept;
  for (int i = 1; i <= 4; ++i) {
    a.trainer->iterate();
    if (i % 2) continue;  // checkpoint_every: 2
    steps.push_back(a.trainer->env_steps());
    const std::string p = dir + "/policies/policy_" + std::to_string(steps.back()) + ".pt";
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_EQ(slurp(p), slurp(dir + "/policy.pt"));  // the checkpoint's policy, byte for byte
    kept.push_back(slurp(p));
  }
  ASSERT_LT(steps[0], steps[1]);
  EXPECT_NE(kept[0], kept[1]);  // the earlier snapshot is kept, not overwritten
  EXPECT_EQ(slurp(dir + "/policies/policy_" + std::to_string(steps[0]) + ".pt"), kept[0]);
  int n = 0;
  for (const auto& f : fs::directory_iterator(dir + "/policies")) n += f.path().extension() == ".pt";
  EXPECT_EQ(n, 2);  // nothing else there (no temporaries)
  // off by default: policy.pt only
  auto b = build_run_from_file(path, {"train.env_steps=100000"}, plain, nullptr);
  b.trainer->log = nullptr;
  for (int i = 0; i < 2; ++i) b.trainer->iterate();
  EXPECT_TRUE(fs::exists(plain + "/policy.pt"));
  EXPECT_FALSE(fs::exists(plain + "/policies"));
  EXPECT_NE(error_of(kTinyRun, {"train.keep_policies=sometimes"}), "");
}

TEST(RunInfo, EveryStartIsRecordedWithItsConfigAndKernelVariables) {
  const auto path = write_tmp("tgrl_run_info.yaml", kTinyRun);
  const auto dir = empty_tmp_dir("tgrl_run_info");
  const char* had = std::getenv("OPENBLAS_CORETYPE");  // (read at load time: setting it here changes no kernel)
  const std::string previous = had ? had : "";
  ::setenv("OPENBLAS_CORETYPE", "Haswell", 1);
  ::unsetenv("ATEN_CPU_CAPABILITY");
  auto a = build_run_from_file(path, {"train.env_steps=100000"}, dir, nullptr);
  a.trainer->log = nullptr;
  record_run_start(dir, a, "tgrl_train --first");
  for (int i = 0; i < 2; ++i) a.trainer->iterate();
  // a resume with a new budget appends its own entry and keeps the first
  auto b = build_run_from_file(path, {"train.env_steps=200000"}, dir, nullptr);
  b.trainer->log = nullptr;
  b.trainer->load_checkpoint(b.trainer->checkpoint_path());
  record_run_start(dir, b, "tgrl_train --second");
  const YAML::Node info = YAML::LoadFile(dir + "/run_info.yaml");
  ASSERT_TRUE(info["starts"].IsSequence());
  ASSERT_EQ(info["starts"].size(), 2u);
  const YAML::Node first = info["starts"][0], second = info["starts"][1];
  EXPECT_EQ(first["command"].as<std::string>(), "tgrl_train --first");
  EXPECT_EQ(first["from_env_step"].as<int64_t>(), 0);
  EXPECT_EQ(first["config"]["train"]["env_steps"].as<int64_t>(), 100000);
  EXPECT_EQ(first["config"]["seed"].as<int64_t>(), 3);
  EXPECT_EQ(second["from_env_step"].as<int64_t>(), b.trainer->env_steps());
  EXPECT_GT(second["from_env_step"].as<int64_t>(), 0);
  EXPECT_EQ(second["config"]["train"]["env_steps"].as<int64_t>(), 200000);
  EXPECT_EQ(second["environment"]["OPENBLAS_CORETYPE"].as<std::string>(), "Haswell");
  EXPECT_FALSE(second["environment"]["ATEN_CPU_CAPABILITY"]);
  EXPECT_FALSE(first["time"].as<std::string>().empty());
  EXPECT_FALSE(first["cpu"].as<std::string>().empty());
  // The recorded config builds the same run (it is the file plus the overrides).
  const auto again = write_tmp("tgrl_run_info_again.yaml", YAML::Dump(second["config"]));
  EXPECT_NO_THROW(build_run_from_file(again, {}, "", nullptr));
  // A damaged record is an error that names the file, and it is left as it was.
  { std::ofstream(dir + "/run_info.yaml") << "starts: [unclosed\n"; }
  try {
    record_run_start(dir, b, "tgrl_train --third");
    ADD_FAILURE() << "a damaged run_info.yaml was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("run_info.yaml"), std::string::npos) << e.what();
  }
  std::ifstream f(dir + "/run_info.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), "starts: [unclosed\n");
  had ? ::setenv("OPENBLAS_CORETYPE", previous.c_str(), 1) : ::unsetenv("OPENBLAS_CORETYPE");
}

TEST(Training, DeterministicForASeed) {
  const auto path = write_tmp("tgrl_det.yaml", kTinyRun);
  auto a = build_run_from_file(path, {}, "", nullptr);
  auto b = build_run_from_file(path, {}, "", nullptr);
  a.trainer->log = b.trainer->log = nullptr;
  for (int i = 0; i < 3; ++i) a.trainer->iterate(), b.trainer->iterate();
  EXPECT_EQ(probe(*a.trainer), probe(*b.trainer));
}

// Pixel observations (the paper's noisy 3x42x42 Tiger Door image) train end to end: the actor
// steps on one flat observation, the update on packed [N, C, H, W] batches.
TEST(Training, PixelObservationsTrain) {
  const auto path = write_tmp("tgrl_pixels.yaml", kTinyRun);
  auto run = build_run_from_file(path, {"env.obs=pixels"}, "", nullptr);
  run.trainer->log = nullptr;
  for (int i = 0; i < 2; ++i) run.trainer->iterate();
  EXPECT_EQ(run.trainer->episodes(), 8);
  EXPECT_GT(run.trainer->updates(), 0);
}

// Parallel collectors: deterministic whatever the thread timing, every episode counted once.
TEST(Training, ParallelCollectorsAreDeterministic) {
  const auto path = write_tmp("tgrl_par.yaml", kTinyRun);
  auto a = build_run_from_file(path, {"train.collectors=3"}, "", nullptr);
  auto b = build_run_from_file(path, {"train.collectors=3"}, "", nullptr);
  a.trainer->log = b.trainer->log = nullptr;
  a.trainer->iterate(), b.trainer->iterate();
  EXPECT_EQ(a.trainer->episodes(), 4);  // episodes_per_iter, spread over the 3 threads
  for (int i = 0; i < 2; ++i) a.trainer->iterate(), b.trainer->iterate();
  EXPECT_EQ(a.trainer->env_steps(), b.trainer->env_steps());
  EXPECT_EQ(a.trainer->episodes(), b.trainer->episodes());
  EXPECT_EQ(probe(*a.trainer), probe(*b.trainer));
  EXPECT_THROW(build_run_from_file(path, {"train.collectors=0"}, "", nullptr), ConfigError);
}

// A deferred teacher (the ROS teacher node's shape) gives the same episode as asking per step;
// a missing label aborts the episode instead of training on it.
namespace {
class DeferredTeacher : public Teacher {
 public:
  DeferredTeacher(Teacher& inner, int drop) : inner_(inner), drop_(drop) {}
  void reset(uint64_t seed) override {
    inner_.reset(seed);
    seen_.clear();
  }
  ActionDist act(const Vec&) override { return {}; }  // never called: deferred

  bool deferred() const override { return true; }
  std::vector<ActionDist> episode_labels(size_t n) override {
    std::vector<ActionDist> out;
    for (size_t i = 0; i + drop_ < n; ++i) out.push_back(inner_.act(seen_.at(i)));
    return out;
  }
  std::vector<Vec> seen_;

 private:
  Teacher& inner_;
  size_t drop_;
};
// Forwards everything to an inner env (borrowed or owned); the test envs below override a part.
class ForwardingEnv : public Env {
 public:
  explicit ForwardingEnv(Env& inner) : inner_(inner) {}
  explicit ForwardingEnv(std::unique_ptr<Env> owned) : owned_(std::move(owned)), inner_(*owned_) {}
  std::string name() const override { return inner_.name(); }
  ObsSpec student_obs_spec() const override { return inner_.student_obs_spec(); }
  ObsSpec teacher_obs_spec() const override { return inner_.teacher_obs_spec(); }
  ActionSpec action_spec() const override { return inner_.action_spec(); }
  int max_steps() const override { return inner_.max_steps(); }
  Observation reset(uint64_t seed) override { return inner_.reset(seed); }
  StepResult step(const Vec& a) override { return inner_.step(a); }
  std::vector<std::pair<std::string, double>> episode_info() const override { return inner_.episode_info(); }
  GoalSpace goal_space() const override { return inner_.goal_space(); }

 private:
  std::unique_ptr<Env> owned_;
  Env& inner_;
};
// Hands the deferred teacher the privileged observations (a ROS sim sends them to the teacher node).
class RecordingEnv : public ForwardingEnv {
 public:
  RecordingEnv(Env& inner, DeferredTeacher& t) : ForwardingEnv(inner), t_(t) {}
  Observation reset(uint64_t seed) override {
    auto o = ForwardingEnv::reset(seed);
    t_.seen_.clear();  // run_episode resets the teacher after the env
    pending_ = o.teacher;
    return o;
  }
  StepResult step(const Vec& a) override {
    t_.seen_.push_back(pending_);
    auto r = ForwardingEnv::step(a);
    pending_ = r.obs.teacher;
    if (r.terminated || r.truncated) t_.seen_.push_back(pending_);
    return r;
  }

 private:
  DeferredTeacher& t_;
  Vec pending_;
};
}  // namespace

TEST(Training, DeferredTeacherLabelsEqualPerStepLabels) {
  YAML::Node env_cfg = YAML::Load("{name: tiger_door, obs: vector}");
  YAML::Node t_cfg = YAML::Load("{name: oracle, success_rate: 0.5}");
  auto env = envs::make_env(ConfigReader(env_cfg, "env"));
  auto teacher = envs::make_teacher(*env, ConfigReader(t_cfg, "teacher"));
  const auto path = write_tmp("tgrl_deferred.yaml", kTinyRun);
  auto run = build_run_from_file(path, {}, "", nullptr);
  auto actor = run.trainer->algorithm().make_actor(PolicyId::Main);
  for (uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 r1(seed), r2(seed);
    double ag1 = -1, ag2 = -1;
    Episode a = run_episode(*env, teacher.get(), *actor, seed, false, r1, PolicyId::Main, &ag1);
    DeferredTeacher deferred(*teacher, 0);
    RecordingEnv rec(*env, deferred);
    Episode b = run_episode(rec, &deferred, *actor, seed, false, r2, PolicyId::Main, &ag2);
    EXPECT_EQ(a.actions, b.actions);
    EXPECT_EQ(a.teacher, b.teacher);
    EXPECT_EQ(a.teacher.size(), static_cast<size_t>(a.length() + 1) * 4);
    EXPECT_EQ(ag1, ag2);
  }
  DeferredTeacher short_one(*teacher, 1);
  RecordingEnv rec(*env, short_one);
  std::mt19937_64 r3(7);
  EXPECT_THROW(run_episode(rec, &short_one, *actor, 7, false, r3, PolicyId::Main), EpisodeAborted);
}

namespace {
// An env that raises EpisodeAborted (what a timed-out remote sim or teacher raises) on the step
// calls listed in `fail_at`, or on every step if `always`. Calls are counted in `count`, which
// several envs may share (the main env and a parallel collector); `count->ok` counts the steps
// that went through.
struct StepCount {
  std::mutex mu;
  int calls = 0, ok = 0;
};
class FlakyEnv : public ForwardingEnv {
 public:
  FlakyEnv(std::unique_ptr<Env> inner, std::set<int> fail_at, bool always = false,
           std::shared_ptr<StepCount> count = std::make_shared<StepCount>())
      : ForwardingEnv(std::move(inner)), fail_at_(std::move(fail_at)), always_(always), count_(std::move(count)) {}
  StepResult step(const Vec& a) override {
    {
      std::lock_guard<std::mutex> lk(count_->mu);
      if (always_ || fail_at_.count(count_->calls++)) throw EpisodeAborted("flaky env: lost step");
      ++count_->ok;
    }
    return ForwardingEnv::step(a);
  }

 private:
  std::set<int> fail_at_;
  bool always_;
  std::shared_ptr<StepCount> count_;
};
std::unique_ptr<Env> tiny_env() {
  YAML::Node cfg = YAML::Load("{name: tiger_door, obs: vector}");
  return envs::make_env(ConfigReader(cfg, "env"));
}
}  // namespace

TEST(Training, LostEvaluationEpisodesAreRerunWithTheSameSeed) {
  const auto path = write_tmp("tgrl_flaky_eval.yaml", kTinyRun);
  auto plain = build_run_from_file(path, {}, "", nullptr);
  RunHooks hooks;
  hooks.eval_env = [](const Env&) { return std::make_unique<FlakyEnv>(tiny_env(), std::set<int>{1, 2, 9}); };
  auto flaky = build_run_from_file(path, {}, "", nullptr, hooks);
  std::vector<std::string> drops;  // what the trainer logs about the losses
  plain.trainer->log = nullptr;
  collect_drop_lines(*flaky.trainer, drops);
  for (int i = 0; i < 2; ++i) plain.trainer->iterate(), flaky.trainer->iterate();
  ASSERT_NE(plain.trainer->last_eval(), nullptr);
  ASSERT_NE(flaky.trainer->last_eval(), nullptr);
  // The same evaluation episodes and the same training: the lost ones were rerun, not skipped.
  EXPECT_EQ(flaky.trainer->last_eval()->episodes, 2);
  EXPECT_EQ(plain.trainer->last_eval()->success_rate, flaky.trainer->last_eval()->success_rate);
  EXPECT_EQ(plain.trainer->last_eval()->mean_return, flaky.trainer->last_eval()->mean_return);
  EXPECT_EQ(plain.trainer->last_eval()->mean_length, flaky.trainer->last_eval()->mean_length);
  EXPECT_EQ(probe(*plain.trainer), probe(*flaky.trainer));
  EXPECT_EQ(plain.trainer->dropped_episodes(), 0);
  EXPECT_EQ(flaky.trainer->dropped_episodes(), 3);
  EXPECT_EQ(drops, std::vector<std::string>(3, "dropped an evaluation episode (rerunning it): flaky env: lost step"));
  // An evaluation env that never completes a step stops training after 10 tries.
  RunHooks dead;
  dead.eval_env = [](const Env&) { return std::make_unique<FlakyEnv>(tiny_env(), std::set<int>{}, true); };
  auto broken = build_run_from_file(path, {}, "", nullptr, dead);
  broken.trainer->log = nullptr;
  broken.trainer->iterate();
  EXPECT_THROW(broken.trainer->iterate(), EpisodeAborted);
  EXPECT_EQ(broken.trainer->dropped_episodes(), 10);
}

TEST(Training, LostEstimatorEpisodesAreRerunWithTheSameSeed) {
  // The greedy estimator's rollouts run on the evaluation env before the first evaluation, so the
  // losses at its step calls 1, 2 and 9 fall in pi's rollouts. On Lava Crossing with run seed 0
  // those end after a map-dependent number of steps (pi_R's time out), so a rerun on another seed
  // would change the estimate (checked: rerunning on seed + 7k fails here).
  const auto path = write_tmp("tgrl_flaky_estimate.yaml", kTinyRun);
  const std::vector<std::string> ov{"env.name=lava_crossing", "train.env_steps=100000", "algo.estimator=greedy",
                                    "algo.estimate_episodes=3", "algo.mu=0.05", "seed=0"};
  auto lava = [] {
    YAML::Node cfg = YAML::Load("{name: lava_crossing, obs: vector}");
    return envs::make_env(ConfigReader(cfg, "env"));
  };
  auto plain = build_run_from_file(path, ov, "", nullptr);
  RunHooks hooks;
  hooks.eval_env = [lava](const Env&) { return std::make_unique<FlakyEnv>(lava(), std::set<int>{1, 2, 9}); };
  auto flaky = build_run_from_file(path, ov, "", nullptr, hooks);
  std::vector<std::string> drops;
  plain.trainer->log = nullptr;
  collect_drop_lines(*flaky.trainer, drops);
  plain.trainer->iterate(), flaky.trainer->iterate();
  EXPECT_EQ(flaky.trainer->dropped_episodes(), 3);
  EXPECT_EQ(drops, std::vector<std::string>(3, "dropped an estimator episode (rerunning it): flaky env: lost step"));
  // The same rollouts (returns and lengths) and so the same dual step and training.
  for (const char* key : {"estimate_return_main", "estimate_return_aux", "estimate_env_steps"}) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(std::isfinite(iteration_stat(*plain.trainer, key)));
    EXPECT_EQ(iteration_stat(*plain.trainer, key), iteration_stat(*flaky.trainer, key));
  }
  EXPECT_EQ(plain.trainer->algorithm().lambda(), flaky.trainer->algorithm().lambda());
  EXPECT_EQ(probe(*plain.trainer, 100), probe(*flaky.trainer, 100));
}

TEST(Training, LostTrainingEpisodesAreDroppedAndRetried) {
  const auto path = write_tmp("tgrl_flaky_train.yaml", kTinyRun);
  // The first three step calls are lost (so each loses a whole attempt, at its first step), in
  // serial collection and with a parallel collector sharing the count.
  for (const std::string collectors : {"1", "2"}) {
    SCOPED_TRACE("train.collectors=" + collectors);
    auto count = std::make_shared<StepCount>();
    auto flaky = [count](const Env&) -> std::unique_ptr<Env> {
      return std::make_unique<FlakyEnv>(tiny_env(), std::set<int>{0, 1, 2}, false, count);
    };
    RunHooks hooks;
    hooks.env = flaky;
    if (collectors == "2") hooks.collector_env = [flaky](size_t, const Env& e) { return flaky(e); };
    auto run = build_run_from_file(path, {"train.collectors=" + collectors}, "", nullptr, hooks);
    std::vector<std::string> drops;
    collect_drop_lines(*run.trainer, drops);
    run.trainer->iterate();
    EXPECT_EQ(run.trainer->dropped_episodes(), 3);
    EXPECT_EQ(drops, std::vector<std::string>(3, "dropped an episode: flaky env: lost step"));
    EXPECT_EQ(run.trainer->episodes(), 4);  // the iteration's 4 episodes, all complete
    EXPECT_EQ(run.trainer->env_steps(), count->ok);
    EXPECT_EQ(count->calls, count->ok + 3);
  }
  // An env that never completes a step stops training after 10 tries of one episode.
  RunHooks dead;
  dead.env = [](const Env&) { return std::make_unique<FlakyEnv>(tiny_env(), std::set<int>{}, true); };
  auto broken = build_run_from_file(path, {}, "", nullptr, dead);
  broken.trainer->log = nullptr;
  EXPECT_THROW(broken.trainer->iterate(), EpisodeAborted);
  EXPECT_EQ(broken.trainer->dropped_episodes(), 10);
  EXPECT_EQ(broken.trainer->env_steps(), 0);
}

// ---------------------------------------------------------------- learning smoke tests
// Imitation of a state-dependent teacher on a toy buffer: every guided learner must learn it.
class Smoke : public ::testing::TestWithParam<std::string> {};
TEST_P(Smoke, LearnsTeacherOnToyBufferInSeconds) {
  set_compute_threads(1);
  ObsSpec os{{4}};
  ActionSpec as;
  as.n = 4;
  YAML::Node cfg = YAML::Load(GetParam());
  auto algo = make_algorithm({os, as, 0}, ConfigReader(cfg, "smoke"));
  ReplayBuffer buf(4, 1, 4, {});
  std::mt19937_64 rng(0);
  for (int e = 0; e < 20; ++e) {
    Episode ep;
    const int L = 5 + static_cast<int>(rng() % 20);
    for (int t = 0; t <= L; ++t) {
      for (int i = 0; i < 4; ++i) ep.obs.push_back(i == t % 4 ? 1.f : 0.f);
      for (int k = 0; k < 4; ++k) ep.teacher.push_back(k == t % 4 ? 1.f : 0.f);
      if (t < L) ep.actions.push_back(static_cast<float>(rng() % 4)), ep.rewards.push_back(0.f);
    }
    ep.truncated = true;
    ep.policy = e % 2 ? PolicyId::Aux : PolicyId::Main;
    buf.add(ep);
  }
  for (int u = 0; u < 300; ++u) {
    Stats st = algo->update(buf.sample(8, 0.9, rng));
    for (auto& kv : st) ASSERT_TRUE(std::isfinite(kv.second)) << kv.first;
  }
  auto actor = algo->make_actor(PolicyId::Main);
  double p = 0;
  for (int t = 0; t < 12; ++t) {
    Vec o(4, 0.f);
    o[t % 4] = 1.f;
    actor->act(o, true, rng);
    p += actor->last_distribution()[t % 4] / 12;
  }
  EXPECT_GT(p, 0.75) << GetParam();  // chance: 0.25
}
INSTANTIATE_TEST_SUITE_P(Algorithms, Smoke,
                         ::testing::Values("{name: tsl, net: {lstm: 32}}", "{name: tsl, loss: supervised, net: {lstm: 32}}",
                                           "{name: fixed, coef: 1.0, net: {lstm: 32}}",
                                           "{name: tgrl, alpha: 3, lambda_init: 0, net: {lstm: 32}}",
                                           "{name: cosil, coef_init: 1.0, net: {lstm: 32}}", "{name: advisor, net: {lstm: 32}}",
                                           "{name: pbrs, net: {lstm: 32}}"));
