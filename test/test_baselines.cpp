// The baselines of baselines.md (COSIL, ADVISOR-off, PBRS): each rule on a hand-computed case,
// each learner on a tiny batch, the registry, config refusals, and an end-to-end run per
// baseline that resumes exactly from a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "run_setup.hpp"
#include "trainer_probe.hpp"
#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/baselines.hpp"
#include "tgrl_core/config.hpp"
#include "tgrl_core/replay_buffer.hpp"

using namespace tgrl;
namespace fs = std::filesystem;

namespace {

double stat(const Stats& st, const std::string& k) {
  for (auto& kv : st)
    if (kv.first == k) return kv.second;
  ADD_FAILURE() << "no stat " << k;
  return std::nan("");
}

/// One episode on 4 one-hot observations; the teacher always says action t % 4.
Episode toy_episode(int L, std::mt19937_64& rng, float reward = 0.f, bool terminated = false) {
  Episode ep;
  for (int t = 0; t <= L; ++t) {
    for (int i = 0; i < 4; ++i) ep.obs.push_back(i == t % 4 ? 1.f : 0.f);
    for (int k = 0; k < 4; ++k) ep.teacher.push_back(k == t % 4 ? 1.f : 0.f);
    if (t < L) ep.actions.push_back(static_cast<float>(rng() % 4)), ep.rewards.push_back(reward);
  }
  ep.terminated = terminated;
  ep.truncated = !terminated;
  return ep;
}

/// Four toy episodes of 5 steps (reward 1; every other one terminated) and a buffer holding them.
struct ToyEpisodes {
  std::vector<Episode> eps;
  ReplayBuffer buf;
  explicit ToyEpisodes(std::mt19937_64& rng) : buf(4, 1, 4, {}) {
    for (int e = 0; e < 4; ++e) eps.push_back(toy_episode(5, rng, 1.f, e % 2 == 0));
    for (auto& e : eps) buf.add(e);
  }
};

std::unique_ptr<Algorithm> make(const std::string& yaml) {
  ObsSpec os{{4}};
  ActionSpec as;
  as.n = 4;
  YAML::Node cfg = YAML::Load(yaml);
  return make_algorithm({os, as, 0}, ConfigReader(cfg, "test"));
}

}  // namespace

// ---------------------------------------------------------------- COSIL
TEST(Cosil, CoefficientRisesWhenDivergenceAboveTarget) {
  CosilCoefficient c({1.0, 0.01, 3e-3});
  EXPECT_DOUBLE_EQ(c.coef(), 0.01);
  const double g = c.step(2.0);          // H^X 2 > D_bar 1
  EXPECT_DOUBLE_EQ(g, -0.01 * (2.0 - 1.0));  // dL/dlog c = -c (H^X - D_bar)
  // Adam's first step moves by lr (times |g| / (|g| + eps)) against the gradient.
  EXPECT_NEAR(c.log_coef(), std::log(0.01) + 3e-3, 1e-8);
  EXPECT_GT(c.coef(), 0.01);
}

TEST(Cosil, CoefficientFallsWhenBelowTargetAndIsClamped) {
  CosilCoefficient lo({1.0, 0.5, 3e-3});
  lo.step(0.2);
  EXPECT_NEAR(lo.log_coef(), std::log(0.5) - 3e-3, 1e-8);
  CosilCoefficient floor({1.0, 0.01, 3e-3});
  for (int i = 0; i < 10; ++i) floor.step(0.0);
  EXPECT_NEAR(floor.coef(), 0.01, 1e-12);  // never below 0.01
  CosilCoefficient ceil({1.0, 2.99, 0.1});
  for (int i = 0; i < 50; ++i) ceil.step(18.0);
  EXPECT_NEAR(ceil.coef(), 3.0, 1e-12);  // never above 3
  const double before = ceil.log_coef();
  EXPECT_EQ(ceil.step(std::nan("")), 0.0);  // skipped
  EXPECT_EQ(ceil.log_coef(), before);
}

TEST(Cosil, SerializeRoundTripAndBadConfig) {
  CosilCoefficient a({0.3, 0.01, 3e-3});
  for (double h : {2.0, 0.1, 5.0}) a.step(h);
  CosilCoefficient b({0.3, 0.01, 3e-3});
  b.deserialize(a.serialize());
  a.step(1.0), b.step(1.0);
  EXPECT_EQ(a.log_coef(), b.log_coef());  // moments restored too
  EXPECT_THROW(CosilCoefficient({1.0, 5.0, 3e-3}), std::invalid_argument);
  EXPECT_THROW(b.deserialize("x"), std::runtime_error);
}

TEST(Cosil, LearnerMovesCoefficientWithBatchDivergence) {
  std::mt19937_64 rng(0);
  ReplayBuffer buf(4, 1, 4, {});
  for (int e = 0; e < 4; ++e) buf.add(toy_episode(6, rng));
  // A near-uniform pi against a one-hot teacher: H^X ~ 3/4 * 18 = 13.5.
  auto hi = make("{name: cosil, target_divergence: 1.0, net: {lstm: 16, mlp: [16]}}");
  Stats st = hi->update(buf.sample(4, 0.9, rng));
  EXPECT_NEAR(stat(st, "divergence"), 13.5, 1.5);
  EXPECT_GT(hi->coef(), 0.01);
  auto lo = make("{name: cosil, target_divergence: 18.0, coef_init: 1.0, net: {lstm: 16, mlp: [16]}}");
  lo->update(buf.sample(4, 0.9, rng));
  EXPECT_LT(lo->coef(), 1.0);
}

// ---------------------------------------------------------------- ADVISOR
TEST(Advisor, WeightByHand) {
  const float onehot[4] = {0, 1, 0, 0};
  const float minus_inf = -std::numeric_limits<float>::infinity();
  const float aux_same[4] = {minus_inf, 0.f, minus_inf, minus_inf};  // pi_aux == teacher
  EXPECT_DOUBLE_EQ(advisor_weight(4, onehot, aux_same, 1.0, 18.0), 1.0);
  const float aux_far[4] = {std::log(0.5f), -5.f, std::log(0.3f), std::log(0.2f)};
  EXPECT_NEAR(advisor_weight(4, onehot, aux_far, 1.0, 18.0), std::exp(-5.0), 1e-9);
  EXPECT_NEAR(advisor_weight(4, onehot, aux_far, 2.0, 18.0), std::exp(-10.0), 1e-12);
  const float aux_never[4] = {0.f, minus_inf, minus_inf, minus_inf};  // pi_aux(a*) = 0: clipped at -18
  EXPECT_NEAR(advisor_weight(4, onehot, aux_never, 1.0, 18.0), std::exp(-18.0), 1e-15);
  const float soft[2] = {0.5f, 0.5f};
  const float aux_soft[2] = {std::log(0.25f), std::log(0.75f)};
  const double kl = 0.5 * std::log(0.5 / 0.25) + 0.5 * std::log(0.5 / 0.75);
  EXPECT_NEAR(advisor_weight(2, soft, aux_soft, 1.0, 18.0), std::exp(-kl), 1e-6);
}

TEST(Advisor, LossIsWeightedCrossEntropyPlusRl) {
  std::mt19937_64 rng(1);
  ReplayBuffer buf(4, 1, 4, {});
  buf.add(toy_episode(1, rng, 1.f, true));  // one transition: the batch means are that transition's values
  auto algo = make("{name: advisor, net: {lstm: 16, mlp: [16]}}");
  for (int u = 0; u < 3; ++u) {
    Stats st = algo->update(buf.sample(1, 0.9, rng));
    const double w = stat(st, "advisor_w");
    EXPECT_GT(w, 0.0);
    EXPECT_LT(w, 1.0);
    EXPECT_NEAR(stat(st, "loss_pi"), w * stat(st, "loss_ce") + (1 - w) * stat(st, "loss_rl"), 1e-5);
    EXPECT_DOUBLE_EQ(algo->coef(), w);
  }
  // The auxiliary imitator learns the teacher, so w grows toward 1.
  double w0 = algo->coef();
  for (int u = 0; u < 200; ++u) algo->update(buf.sample(1, 0.9, rng));
  EXPECT_GT(algo->coef(), w0);
  EXPECT_GT(algo->coef(), 0.5);
}

// ---------------------------------------------------------------- PBRS
TEST(Pbrs, ShapedRewardByHand) {
  EXPECT_DOUBLE_EQ(pbrs_shaped_reward(1.0, 0.9, 2.0, 0.5, 1.0), 1.0 + 0.9 * 2.0 - 0.5);  // not_done 1
  EXPECT_DOUBLE_EQ(pbrs_shaped_reward(1.0, 0.9, 2.0, 0.5, 0.0), 1.0 - 0.5);  // V_f(terminal) = 0
  EXPECT_DOUBLE_EQ(pbrs_shaped_reward(0.0, 0.9, 0.0, 0.0, 1.0), 0.0);
}

TEST(Pbrs, ImitatesThenShapesAfterImitationSteps) {
  std::mt19937_64 rng(2);
  ToyEpisodes toy(rng);
  auto& [eps, buf] = toy;
  auto algo = make("{name: pbrs, imitation_steps: 12, net: {lstm: 16, mlp: [16]}}");
  EXPECT_EQ(stat(algo->update(buf.sample(4, 0.9, rng)), "phase"), 1.0);
  algo->end_iteration({&eps[0], &eps[1]});  // 10 < 12 steps
  EXPECT_EQ(stat(algo->update(buf.sample(4, 0.9, rng)), "phase"), 1.0);
  algo->end_iteration({&eps[2]});  // 15 >= 12
  Stats st = algo->update(buf.sample(4, 0.9, rng));
  EXPECT_EQ(stat(st, "phase"), 2.0);
  EXPECT_TRUE(std::isfinite(stat(st, "shaping")));
  EXPECT_THROW(algo->make_actor(PolicyId::Aux), std::logic_error);
}

// potential_scale 0 is the no-shaping ablation: phase 2 learns from the raw reward.
TEST(Pbrs, PotentialScaleZeroLeavesTheRewardUnshaped) {
  for (double scale : {0.0, 1.0}) {
    std::mt19937_64 rng(3);
    ToyEpisodes toy(rng);
    auto& [eps, buf] = toy;
    auto algo = make("{name: pbrs, imitation_steps: 1, potential_scale: " + std::to_string(scale) +
                     ", net: {lstm: 16, mlp: [16]}}");
    algo->update(buf.sample(4, 0.9, rng));  // phase 1 fits V_f a little
    algo->end_iteration({&eps[0]});
    Stats st = algo->update(buf.sample(4, 0.9, rng));
    ASSERT_EQ(stat(st, "phase"), 2.0);
    if (scale == 0.0)
      EXPECT_EQ(stat(st, "shaping"), 0.0);
    else
      EXPECT_NE(stat(st, "shaping"), 0.0);
  }
}

// ---------------------------------------------------------------- registry and configs
TEST(Baselines, RegistryListsThem) {
  for (const char* n : {"cosil", "advisor", "pbrs", "rl", "fixed", "tsl", "tgrl"})
    EXPECT_TRUE(algorithm_registry().contains(n)) << n;
}

namespace {
std::string error_of(const std::string& algo) {
  try {
    make(algo);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Baselines, RefuseBadKeys) {
  EXPECT_NE(error_of("{name: cosil, target_divergence: -1}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: cosil, target_divergence: 20}").find("ce_clip"), std::string::npos);
  EXPECT_NE(error_of("{name: cosil, coef_init: 5}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: cosil, coef_lr: -1}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: advisor, kl_tau: -1}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: pbrs, imitation_steps: -5}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: pbrs, potential_scale: -1}").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("{name: advisor, alpha: 3}").find("alpha"), std::string::npos);  // TGRL's key: unknown here
  EXPECT_EQ(error_of("{name: cosil, target_divergence: 0.3}"), "");
  ActionSpec box;
  box.kind = ActionSpec::Kind::Box;
  box.n = 2;
  box.low.assign(2, -1.f);
  box.high.assign(2, 1.f);
  for (const char* n : {"cosil", "advisor", "pbrs"}) {
    YAML::Node cfg = YAML::Load(std::string("{name: ") + n + "}");
    EXPECT_THROW(make_algorithm({ObsSpec{{4}}, box, 0}, ConfigReader(cfg, "test")), ConfigError) << n;
  }
}

// ---------------------------------------------------------------- TGRL's imitation critic
TEST(Tgrl, ImitationGammaIsTheHorizonOfTheImitationCritic) {
  // Random actions in episodes whose teacher says t % 4: Q_I, the clipped cross-entropy of the
  // steps after this one, is negative at the default discount and 0 at imitation_gamma 0 (the
  // teacher term is then the current step's only).
  double q_i[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    std::mt19937_64 rng(5);
    ToyEpisodes toy(rng);
    auto algo = make(std::string("{name: tgrl, net: {lstm: 16, mlp: [16]}") + (k ? ", imitation_gamma: 0}" : "}"));
    Stats st;
    for (int u = 0; u < 300; ++u) st = algo->update(toy.buf.sample(4, 0.9, rng));
    q_i[k] = stat(st, "q_i");
  }
  EXPECT_LT(q_i[0], -2.0);  // -3.6 when written
  EXPECT_NEAR(q_i[1], 0.0, 0.1);
  EXPECT_NE(error_of("{name: tgrl, imitation_gamma: 1.5}").find("out of range"), std::string::npos);
}

// ---------------------------------------------------------------- end to end, exact resume

class EndToEnd : public ::testing::TestWithParam<std::string> {};
TEST_P(EndToEnd, TrainsAndResumesExactly) {
  const std::string yaml = std::string(R"(seed: 3
env: {name: tiger_door, obs: vector}
teacher: {name: oracle}
algo: )") + GetParam() + R"(
train: {env_steps: 100000, episodes_per_iter: 4, updates_per_iter: 3, batch: 4, start_episodes: 2,
        eval_every: 2, eval_episodes: 2, final_eval_episodes: 2, checkpoint_every: 2}
)";
  const auto path = (fs::temp_directory_path() / "tgrl_baseline_resume.yaml").string();
  std::ofstream(path) << yaml;
  const auto dir_a = (fs::temp_directory_path() / "tgrl_bl_resume_a").string();
  const auto dir_b = (fs::temp_directory_path() / "tgrl_bl_resume_b").string();
  fs::remove_all(dir_a);
  fs::remove_all(dir_b);
  auto a = build_run_from_file(path, {}, dir_a, nullptr);
  a.trainer->log = nullptr;
  for (int i = 0; i < 2; ++i) a.trainer->iterate();
  const Stats at_checkpoint = a.trainer->last_stats();
  const int64_t steps_at_checkpoint = a.trainer->env_steps();
  fs::create_directories(dir_b);
  fs::copy_file(a.trainer->checkpoint_path(), dir_b + "/checkpoint.tgrl");
  for (int i = 0; i < 2; ++i) a.trainer->iterate();
  for (auto& kv : a.trainer->last_stats()) EXPECT_TRUE(std::isfinite(kv.second)) << kv.first;
  auto b = build_run_from_file(path, {}, dir_b, nullptr);
  b.trainer->log = nullptr;
  b.trainer->load_checkpoint(b.trainer->checkpoint_path());
  for (int i = 0; i < 2; ++i) b.trainer->iterate();
  ASSERT_EQ(a.trainer->iterations(), 4);
  ASSERT_EQ(b.trainer->iterations(), 4);
  EXPECT_EQ(a.trainer->env_steps(), b.trainer->env_steps());
  EXPECT_EQ(a.trainer->algorithm().coef(), b.trainer->algorithm().coef());
  EXPECT_EQ(probe(*a.trainer), probe(*b.trainer));
  EXPECT_EQ(a.trainer->last_stats(), b.trainer->last_stats());
  if (GetParam().find("imitation_steps: 650,") != std::string::npos) {  // the switch lies after the checkpoint
    EXPECT_LT(steps_at_checkpoint, 650);
    EXPECT_EQ(stat(at_checkpoint, "phase"), 1.0);
    EXPECT_EQ(stat(a.trainer->last_stats(), "phase"), 2.0) << a.trainer->env_steps();
  }
}
INSTANTIATE_TEST_SUITE_P(Baselines, EndToEnd,
                         ::testing::Values("{name: cosil, net: {lstm: 16, mlp: [16]}}",
                                           "{name: advisor, net: {lstm: 16, mlp: [16]}}",
                                           // shaping from iteration 2 (the phase comes back from the checkpoint),
                                           // later (the step count comes back), never (imitation throughout)
                                           "{name: pbrs, imitation_steps: 1, net: {lstm: 16, mlp: [16]}}",
                                           "{name: pbrs, imitation_steps: 650, net: {lstm: 16, mlp: [16]}}",
                                           "{name: pbrs, imitation_steps: 100000, net: {lstm: 16, mlp: [16]}}"));
