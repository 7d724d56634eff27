// Continuous (Box) learners: SAC, TSL, fixed-coefficient and TGRL on toy reaching tasks, the
// clipped imitation term, exact save/load, the policy-as-teacher loader and input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/policy_teacher.hpp"
#include "tgrl_core/trainer.hpp"

using namespace tgrl;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 2;

ActionSpec box(int n = kDim, float lo = -2.f, float hi = 2.f) {
  ActionSpec a;
  a.kind = ActionSpec::Kind::Box;
  a.n = n;
  a.low.assign(n, lo);
  a.high.assign(n, hi);
  return a;
}

/// Reach: a goal g in [-1.5, 1.5]^2 is drawn per episode; each of 5 steps pays -mean_i |a_i - g_i|.
/// The teacher always sees g; the student sees it only when `visible`.
class ReachEnv : public Env {
 public:
  explicit ReachEnv(bool visible) : visible_(visible) {}
  std::string name() const override { return "reach"; }
  ObsSpec student_obs_spec() const override { return {{kDim}}; }
  ObsSpec teacher_obs_spec() const override { return {{kDim}}; }
  ActionSpec action_spec() const override { return box(); }
  int max_steps() const override { return 5; }
  Observation reset(uint64_t seed) override {
    std::mt19937_64 r(seed);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    for (auto& x : g_) x = u(r);
    t_ = 0;
    return obs();
  }
  StepResult step(const Vec& a) override {
    if (a.size() != kDim) throw InvalidInput("reach: action size");
    StepResult r;
    double d = 0;
    for (int i = 0; i < kDim; ++i) {
      if (!std::isfinite(a[i]) || a[i] < -2.f || a[i] > 2.f) throw InvalidInput("reach: action out of range");
      d += std::abs(a[i] - g_[i]) / kDim;
    }
    r.success = d < 0.25;
    r.reward = -d;
    r.truncated = ++t_ >= 5;
    r.obs = obs();
    return r;
  }

 private:
  Observation obs() const {
    Observation o;
    o.teacher = Vec(g_.begin(), g_.end());
    o.student = visible_ ? o.teacher : Vec(kDim, 0.f);
    return o;
  }
  bool visible_;
  std::array<float, kDim> g_{};
  int t_ = 0;
};

/// A Gaussian teacher at sign * g (sign -1: a misleading teacher).
class GoalTeacher : public Teacher {
 public:
  explicit GoalTeacher(float sign) : sign_(sign) {}
  ActionDist act(const Vec& o) override {
    ActionDist d;
    for (float x : o) d.mean.push_back(sign_ * x), d.std.push_back(0.2f);
    return d;
  }

 private:
  float sign_;
};

std::unique_ptr<Algorithm> make(const std::string& yaml, uint64_t seed = 0, ActionSpec as = box()) {
  YAML::Node cfg = YAML::Load(yaml);
  return make_algorithm({ObsSpec{{kDim}}, as, seed}, ConfigReader(cfg, "test"));
}

const char* kSmallNet = "net: {lstm: 16, obs_embed: 16, action_embed: 8, mlp: [64, 64]}";

std::string algo_yaml(const std::string& body) { return "{" + body + ", " + kSmallNet + "}"; }

TrainConfig small_train(int64_t steps) {
  TrainConfig tc;
  tc.env_steps = steps;
  tc.episodes_per_iter = 10;
  tc.updates_per_iter = 40;
  tc.batch = 16;
  tc.start_episodes = 10;
  tc.eval_every = 1000;
  tc.eval_episodes = 20;
  tc.final_eval_episodes = 20;
  tc.checkpoint_every = 0;
  return tc;
}

std::unique_ptr<Trainer> trainer(const std::string& yaml, bool visible, Teacher* teacher_raw, int64_t steps,
                                 uint64_t seed = 1) {
  std::unique_ptr<Teacher> teacher(teacher_raw);
  auto t = std::make_unique<Trainer>(small_train(steps), std::make_unique<ReachEnv>(visible),
                                     std::make_unique<ReachEnv>(visible), std::move(teacher), make(yaml, seed), "",
                                     seed);
  t->log = nullptr;
  return t;
}

/// A buffer of random-action episodes with the goal visible and the teacher's labels at g.
ReplayBuffer toy_buffer(std::mt19937_64& rng, float teacher_std = 0.2f) {
  ReplayBuffer buf(kDim, kDim, 2 * kDim, {});
  std::uniform_real_distribution<float> u(-1.5f, 1.5f), ua(-2.f, 2.f);
  for (int e = 0; e < 20; ++e) {
    Episode ep;
    const float g[2] = {u(rng), u(rng)};
    for (int t = 0; t <= 5; ++t) {
      ep.obs.insert(ep.obs.end(), g, g + 2);
      ep.teacher.insert(ep.teacher.end(), {g[0], g[1], teacher_std, teacher_std});
      if (t < 5) {
        const float a[2] = {ua(rng), ua(rng)};
        ep.actions.insert(ep.actions.end(), a, a + 2);
        ep.rewards.push_back(-0.5f * (std::abs(a[0] - g[0]) + std::abs(a[1] - g[1])));
      }
    }
    ep.truncated = true;
    ep.policy = e % 2 ? PolicyId::Aux : PolicyId::Main;
    buf.add(ep);
  }
  return buf;
}

/// Mean |deterministic action - g| over fixed goals.
double mean_error(Algorithm& a) {
  auto actor = a.make_actor(PolicyId::Main);
  std::mt19937_64 rng(0);
  double err = 0;
  const float goals[4][2] = {{-1.2f, 0.4f}, {0.9f, -0.8f}, {0.1f, 1.3f}, {-0.5f, -1.4f}};
  for (auto& g : goals) {
    actor->reset();
    Vec act = actor->act(Vec(g, g + 2), true, rng);
    err += (std::abs(act[0] - g[0]) + std::abs(act[1] - g[1])) / 8;
  }
  return err;
}

// Deterministic actions of one policy over a few steps of one episode (recurrent), the
// observation {0.3 t - 0.4, 0.2 - 0.1 t} followed by `extra` (for widened actors).
Vec deterministic_actions(Algorithm& a, PolicyId p, const std::vector<float>& extra = {}) {
  auto actor = a.make_actor(p);
  std::mt19937_64 r(0);
  Vec out;
  for (int t = 0; t < 4; ++t) {
    Vec o{0.3f * t - 0.4f, 0.2f - 0.1f * t};
    o.insert(o.end(), extra.begin(), extra.end());
    for (float x : actor->act(o, true, r)) out.push_back(x);
  }
  return out;
}
}  // namespace

// ---------------------------------------------------------------- learning
TEST(ContinuousSac, RewardOnlyImprovesReturnOnReach) {
  set_compute_threads(1);
  auto t = trainer(algo_yaml("name: rl"), true, nullptr, 2000);
  const double before = t->evaluate(20, 77).mean_return;
  while (t->iterate()) {
  }
  const double after = t->evaluate(20, 77).mean_return;
  // an untrained actor sits near 0: about -0.75 per step; the goal is visible, so SAC can reach it
  EXPECT_GT(after, before + 1.5) << before << " -> " << after;
  EXPECT_GT(after, -1.0);
}

class ContinuousSmoke : public ::testing::TestWithParam<std::string> {};
TEST_P(ContinuousSmoke, ImitationMovesTheMeanToTheTeacher) {
  set_compute_threads(1);
  auto algo = make(algo_yaml(GetParam()));
  std::mt19937_64 rng(0);
  ReplayBuffer buf = toy_buffer(rng);
  const double before = mean_error(*algo);
  for (int u = 0; u < 300; ++u) {
    Stats st = algo->update(buf.sample(8, 0.9, rng));
    for (auto& kv : st) ASSERT_TRUE(std::isfinite(kv.second)) << kv.first;
  }
  const double after = mean_error(*algo);
  EXPECT_LT(after, 0.2) << GetParam() << ": " << before << " -> " << after;
}
INSTANTIATE_TEST_SUITE_P(Algorithms, ContinuousSmoke,
                         ::testing::Values("name: tsl, loss: supervised", "name: tsl", "name: fixed, coef: 1.0",
                                           "name: tgrl, lambda_init: 0"));

TEST(ContinuousSac, TslSupervisedMatchesTeacherStdToo) {
  set_compute_threads(1);
  auto algo = make(algo_yaml("name: tsl, loss: supervised"));
  std::mt19937_64 rng(1);
  ReplayBuffer buf = toy_buffer(rng, 0.6f);
  for (int u = 0; u < 1000; ++u) algo->update(buf.sample(8, 0.9, rng));
  auto actor = algo->make_actor(PolicyId::Main);
  actor->act({0.f, 0.f}, true, rng);
  Vec d = actor->last_distribution();  // at g = 0: mean 0, std 0.6 (env units)
  EXPECT_NEAR(d[0], 0.0, 0.1);
  EXPECT_NEAR(d[2], 0.6, 0.1);
}

// The multiplier follows J_R(pi) - J_R(pi_R) (Proposition 3 on the replay buffer): early on, pi
// guided by a good teacher beats pi_R (reward only), so lambda falls and c rises; a misleading
// teacher makes pi worse than pi_R, so lambda rises and c falls. gamma = 0 makes the critics plain
// reward regressions (fast). (Measured with 20 rollouts each: at 400 steps J_R(pi) -0.58 vs
// J_R(pi_R) -2.17 with the good teacher, -7.1 vs -2.9 with the misleading one.)
TEST(ContinuousTgrl, MultiplierFollowsTheTeacherQuality) {
  set_compute_threads(1);
  const std::string y = algo_yaml("name: tgrl, gamma: 0.0, mu: 0.05");
  auto good = trainer(y, true, new GoalTeacher(1.f), 400);
  auto bad = trainer(y, true, new GoalTeacher(-1.f), 400);
  while (good->iterate()) {
  }
  while (bad->iterate()) {
  }
  EXPECT_LT(good->algorithm().lambda(), 9.0);
  EXPECT_GT(good->algorithm().coef(), 0.3);
  EXPECT_GT(bad->algorithm().lambda(), 9.0);
  EXPECT_LT(bad->algorithm().coef(), 0.3);
  // Box agreement: mean |a_pi - teacher mean|; the guided student stays nearer its good teacher
  const double near = good->evaluate(10, 5).agreement, far = bad->evaluate(10, 5).agreement;
  EXPECT_GE(near, 0.0);
  EXPECT_LT(near, far);
}

TEST(ContinuousTgrl, MonteCarloEstimatorDirection) {
  auto up = make(algo_yaml("name: tgrl, estimator: monte_carlo, mu: 0.1, lambda_step: iteration"));
  auto down = make(algo_yaml("name: tgrl, estimator: monte_carlo, mu: 0.1, lambda_step: iteration"));
  Episode m, a;
  m.rewards = {-1.f, -1.f};
  a.rewards = {-3.f, -3.f};
  a.policy = PolicyId::Aux;
  up->end_iteration({&m, &a});  // pi better: lambda down, c up
  EXPECT_LT(up->lambda(), 9.0);
  EXPECT_GT(up->coef(), 0.3);
  m.policy = PolicyId::Aux;
  a.policy = PolicyId::Main;
  down->end_iteration({&m, &a});
  EXPECT_GT(down->lambda(), 9.0);
}

TEST(ContinuousTgrl, MonteCarloStepsOncePerUpdateWithLambdaStepUpdate) {
  // The same iteration (3 updates, then pi's episode beats pi_R's): `update` takes the
  // Monte-Carlo step 3 times, `iteration` once. The normalizer sees the same spread each step, so
  // the moves differ exactly 3x.
  set_compute_threads(1);
  Episode m, a;
  m.rewards = {-1.f, -1.f};
  a.rewards = {-3.f, -3.f};
  a.policy = PolicyId::Aux;
  double moved[2];
  int i = 0;
  for (const char* step : {"update", "iteration"}) {
    auto algo = make(algo_yaml(std::string("name: tgrl, estimator: monte_carlo, mu: 0.1, lambda_step: ") + step));
    std::mt19937_64 rng(3);
    ReplayBuffer buf = toy_buffer(rng);
    for (int u = 0; u < 3; ++u) algo->update(buf.sample(4, 0.9, rng));
    EXPECT_EQ(algo->lambda(), 9.0) << step << ": Monte-Carlo moves lambda only at the iteration's end";
    algo->end_iteration({&m, &a});
    moved[i++] = 9.0 - algo->lambda();
    algo->end_iteration({&m, &a});  // no updates since: `update` takes no step, `iteration` one
    if (std::string(step) == "update") EXPECT_EQ(9.0 - algo->lambda(), moved[0]);
  }
  EXPECT_GT(moved[1], 0.0);
  EXPECT_NEAR(moved[0], 3.0 * moved[1], 1e-9);
}

TEST(ContinuousTgrl, ImitationTermIsClipped) {
  set_compute_threads(1);
  // A far, very narrow teacher: log pi_bar is about -1e5 unclipped.
  auto algo = make(algo_yaml("name: tgrl, ce_clip: 2.0, teacher_std_min: 0.001"));
  std::mt19937_64 rng(2);
  ReplayBuffer buf(kDim, kDim, 2 * kDim, {});
  Episode ep;
  for (int t = 0; t <= 4; ++t) {
    ep.obs.insert(ep.obs.end(), {0.f, 0.f});
    ep.teacher.insert(ep.teacher.end(), {2.f, -2.f, 0.001f, 0.001f});
    if (t < 4) ep.actions.insert(ep.actions.end(), {0.f, 0.f}), ep.rewards.push_back(0.f);
  }
  ep.truncated = true;
  buf.add(ep);
  for (int u = 0; u < 20; ++u) {
    Stats st = algo->update(buf.sample(2, 0.9, rng));
    for (auto& kv : st) {
      ASSERT_TRUE(std::isfinite(kv.second)) << kv.first;
      if (kv.first == "imitation") EXPECT_DOUBLE_EQ(kv.second, -2.0);
    }
  }
}

// ---------------------------------------------------------------- state
TEST(ContinuousSac, SaveLoadStateGivesIdenticalNextUpdates) {
  set_compute_threads(1);
  for (const char* y : {"name: tgrl", "name: rl", "name: tsl, loss: supervised"}) {
    auto a = make(algo_yaml(y), 5);
    std::mt19937_64 rng(3);
    ReplayBuffer buf = toy_buffer(rng);
    for (int u = 0; u < 5; ++u) a->update(buf.sample(4, 0.9, rng));
    auto b = make(algo_yaml(y), 6);  // other initial weights and noise, overwritten by the state
    b->load_state(a->save_state());
    for (int u = 0; u < 3; ++u) {
      const SequenceBatch batch = buf.sample(4, 0.9, rng);
      const Stats sa = a->update(batch), sb = b->update(batch);
      ASSERT_EQ(sa.size(), sb.size());
      for (size_t i = 0; i < sa.size(); ++i) EXPECT_EQ(sa[i].second, sb[i].second) << y << " " << sa[i].first;
    }
    EXPECT_EQ(a->lambda(), b->lambda());
    auto pa = a->make_actor(PolicyId::Main), pb = b->make_actor(PolicyId::Main);
    std::mt19937_64 r1(9), r2(9);
    EXPECT_EQ(pa->act({0.3f, -0.2f}, false, r1), pb->act({0.3f, -0.2f}, false, r2)) << y;
  }
}

TEST(ContinuousSac, WrongAlgorithmStateIsRefused) {
  auto a = make(algo_yaml("name: rl"));
  auto b = make(algo_yaml("name: fixed"));
  EXPECT_THROW(b->load_state(a->save_state()), std::runtime_error);
}

// ---------------------------------------------------------------- policy teacher
TEST(PolicyTeacher, RoundTripGivesTheActorsDeterministicAction) {
  set_compute_threads(1);
  const auto path = (fs::temp_directory_path() / "tgrl_policy_teacher.pt").string();
  auto algo = make(algo_yaml("name: rl"));
  std::mt19937_64 rng(4);
  ReplayBuffer buf = toy_buffer(rng);
  for (int u = 0; u < 10; ++u) algo->update(buf.sample(4, 0.9, rng));
  algo->save_policy(path);
  auto teacher = load_policy_teacher(path, ObsSpec{{kDim}}, box(), {1e-6, false});
  auto actor = algo->make_actor(PolicyId::Main);
  teacher->reset(0);
  for (int t = 0; t < 6; ++t) {  // recurrent: the state carries over the steps
    const Vec o{0.2f * t - 0.5f, 0.1f * t};
    const Vec a = actor->act(o, true, rng);
    const Vec d = actor->last_distribution();
    const ActionDist td = teacher->act(o);
    ASSERT_EQ(td.mean.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_FLOAT_EQ(td.mean[i], a[i]);
      EXPECT_FLOAT_EQ(td.std[i], std::max(1e-6f, d[2 + i]));
      EXPECT_GT(td.std[i], 0.f);
    }
  }
  auto det = load_policy_teacher(path, ObsSpec{{kDim}}, box(), {0.05, true});
  EXPECT_FLOAT_EQ(det->act({0.f, 0.f}).std[1], 0.05f);
}

TEST(PolicyTeacher, BadFilesAndMismatchesAreRefused) {
  const auto dir = fs::temp_directory_path();
  const auto good = (dir / "tgrl_pt_good.pt").string();
  make(algo_yaml("name: rl"))->save_policy(good);
  auto msg = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  const ObsSpec os{{kDim}};
  EXPECT_NE(msg([&] { load_policy_teacher((dir / "nope.pt").string(), os, box()); }).find("does not exist"),
            std::string::npos);
  const auto junk = (dir / "tgrl_pt_junk.pt").string();
  std::ofstream(junk) << "not a policy";
  EXPECT_NE(msg([&] { load_policy_teacher(junk, os, box()); }).find("tgrl_pt_junk.pt"), std::string::npos);
  // a truncated copy of a valid file
  const auto trunc = (dir / "tgrl_pt_trunc.pt").string();
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(trunc, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_NE(msg([&] { load_policy_teacher(trunc, os, box()); }), "");
  // a discrete learner's policy
  const auto disc = (dir / "tgrl_pt_discrete.pt").string();
  {
    ActionSpec d;
    d.n = 3;
    YAML::Node cfg = YAML::Load("{name: rl, net: {lstm: 8, mlp: [8]}}");
    make_algorithm({os, d, 0}, ConfigReader(cfg, "test"))->save_policy(disc);
  }
  EXPECT_NE(msg([&] { load_policy_teacher(disc, os, box()); }).find("not a continuous actor"), std::string::npos);
  const std::string wrong_shape = msg([&] { load_policy_teacher(good, ObsSpec{{kDim + 1}}, box()); });
  static_assert(kDim == 2, "the expected message below spells the shapes out");
  EXPECT_NE(wrong_shape.find("shape [2], the teacher observation is [3]"), std::string::npos) << wrong_shape;
  EXPECT_EQ(ObsSpec::shape_string({3, 15, 15}), "[3, 15, 15]");
  EXPECT_NE(msg([&] { load_policy_teacher(good, os, box(kDim, -1.f, 1.f)); }).find("action space"), std::string::npos);
  EXPECT_NE(msg([&] { load_policy_teacher(good, os, box(kDim + 1)); }).find("action space"), std::string::npos);
  auto t = load_policy_teacher(good, os, box());
  EXPECT_THROW(t->act({0.f}), InvalidInput);
  EXPECT_THROW(t->act({0.f, std::nanf("")}), InvalidInput);
}

// ---------------------------------------------------------------- input checks and config
TEST(ContinuousSac, RefusesBadInputs) {
  auto algo = make(algo_yaml("name: tgrl"));
  auto actor = algo->make_actor(PolicyId::Main);
  std::mt19937_64 rng(0);
  EXPECT_THROW(actor->act({0.f, 0.f, 0.f}, false, rng), InvalidInput);
  EXPECT_THROW(actor->act({INFINITY, 0.f}, false, rng), InvalidInput);
  // every sampled action lies in the box
  for (int i = 0; i < 50; ++i)
    for (float x : actor->act({0.5f, -0.5f}, false, rng)) EXPECT_TRUE(x >= -2.f && x <= 2.f);
  // a batch of another action size
  ReplayBuffer other(kDim, 3, 6, {});
  Episode ep;
  for (int t = 0; t <= 2; ++t) {
    ep.obs.insert(ep.obs.end(), {0.f, 0.f});
    ep.teacher.insert(ep.teacher.end(), {0.f, 0.f, 0.f, 1.f, 1.f, 1.f});
    if (t < 2) ep.actions.insert(ep.actions.end(), {0.f, 0.f, 0.f}), ep.rewards.push_back(0.f);
  }
  ep.truncated = true;
  other.add(ep);
  EXPECT_THROW(algo->update(other.sample(2, 0.9, rng)), InvalidInput);
  // NaN never reaches the learner: the buffer refuses it
  ReplayBuffer buf(kDim, kDim, 2 * kDim, {});
  ep = Episode{};
  ep.obs = {0, 0, 0, 0};
  ep.teacher = {0, 0, 1, 1, 0, 0, 1, 1};
  ep.actions = {std::nanf(""), 0};
  ep.rewards = {0};
  EXPECT_THROW(buf.add(ep), InvalidInput);
}

TEST(ContinuousSac, ConfigIsValidated) {
  EXPECT_NO_THROW(make("{name: tgrl}"));  // the Shadow Hand defaults
  EXPECT_THROW(make(algo_yaml("name: rl, bogus: 1")), ConfigError);
  EXPECT_THROW(make(algo_yaml("name: rl, log_std_min: 3, log_std_max: 1")), ConfigError);
  EXPECT_THROW(make(algo_yaml("name: rl, ce_reduce: max")), ConfigError);
  EXPECT_THROW(make(algo_yaml("name: rl"), 0, box(kDim, 1.f, 1.f)), ConfigError);  // empty box
  ActionSpec no_bounds = box();
  no_bounds.low.clear();
  EXPECT_THROW(make(algo_yaml("name: rl"), 0, no_bounds), ConfigError);
}

TEST(ContinuousSac, InitPolicyWithNewInputsActsAsTheSavedActor) {
  // A policy saved for kDim inputs starts an actor with kDim + 3 (init_policy_new_inputs: 3):
  // whatever the three new inputs hold, it acts as the saved one on the first kDim.
  set_compute_threads(1);
  const auto path = (fs::temp_directory_path() / "tgrl_init_policy_widen.pt").string();
  auto src = make(algo_yaml("name: rl"), 2);
  std::mt19937_64 rng(5);
  ReplayBuffer buf = toy_buffer(rng);
  for (int u = 0; u < 10; ++u) src->update(buf.sample(4, 0.9, rng));
  src->save_policy(path);
  auto wide = [&](const std::string& y, uint64_t seed = 7) {
    YAML::Node cfg = YAML::Load(y);
    return make_algorithm({ObsSpec{{kDim + 3}}, box(), seed}, ConfigReader(cfg, "test"));
  };
  const Vec want = deterministic_actions(*src, PolicyId::Main);
  auto b = wide(algo_yaml("name: tgrl, init_policy: '" + path + "', init_policy_new_inputs: 3"));
  for (const std::vector<float>& extra : {std::vector<float>{0, 0, 0}, {1.5f, -2.f, 0.7f}}) {
    const Vec got = deterministic_actions(*b, PolicyId::Main, extra);
    const Vec got_aux = deterministic_actions(*b, PolicyId::Aux, extra);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR(got[i], want[i], 1e-5) << i;
      EXPECT_NEAR(got_aux[i], want[i], 1e-5) << i;
    }
  }
  // Learning can then give the new inputs weight.
  ReplayBuffer wbuf(kDim + 3, kDim, 2 * kDim, {});
  for (int e = 0; e < 4; ++e) {
    Episode ep;
    for (int t = 0; t <= 3; ++t) {
      for (int k = 0; k < kDim + 3; ++k) ep.obs.push_back(0.1f * (t + k) - 0.2f * e);
      ep.teacher.insert(ep.teacher.end(), {0.f, 0.f, 0.2f, 0.2f});
      if (t < 3) {
        for (int k = 0; k < kDim; ++k) ep.actions.push_back(0.1f * k);
        ep.rewards.push_back(0.5f * t - e);
      }
    }
    ep.truncated = true;
    ep.policy = e % 2 ? PolicyId::Aux : PolicyId::Main;
    wbuf.add(ep);
  }
  for (int u = 0; u < 5; ++u) b->update(wbuf.sample(4, 0.9, rng));
  EXPECT_NE(deterministic_actions(*b, PolicyId::Main, {0, 0, 0}),
            deterministic_actions(*b, PolicyId::Main, {1.5f, -2.f, 0.7f}));

  auto msg = [&](const std::string& y) -> std::string {
    try {
      wide(y);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string p = "init_policy: '" + path + "'";
  // The wrong count, no count (the observations then differ), or a count without a policy.
  EXPECT_NE(msg(algo_yaml("name: rl, " + p + ", init_policy_new_inputs: 2")).find("init_policy_new_inputs"),
            std::string::npos);
  EXPECT_NE(msg(algo_yaml("name: rl, " + p)).find("observations of shape"), std::string::npos);
  EXPECT_NE(msg(algo_yaml("name: rl, init_policy_new_inputs: 3")).find("needs init_policy"), std::string::npos);
}

TEST(ContinuousSac, InitPolicyStartsTheActorsAndTheWarmupHoldsThem) {
  set_compute_threads(1);
  const auto path = (fs::temp_directory_path() / "tgrl_init_policy.pt").string();
  auto src = make(algo_yaml("name: rl"), 2);
  std::mt19937_64 rng(4);
  ReplayBuffer buf = toy_buffer(rng);
  for (int u = 0; u < 10; ++u) src->update(buf.sample(4, 0.9, rng));
  src->save_policy(path);
  const Vec want = deterministic_actions(*src, PolicyId::Main);
  auto b = make(algo_yaml("name: tgrl, init_policy: '" + path + "', actor_warmup_updates: 3"), 7);
  EXPECT_EQ(deterministic_actions(*b, PolicyId::Main), want);
  EXPECT_EQ(deterministic_actions(*b, PolicyId::Aux), want);  // pi_R starts from the same weights
  for (int u = 0; u < 3; ++u) b->update(buf.sample(4, 0.9, rng));
  EXPECT_EQ(deterministic_actions(*b, PolicyId::Main), want) << "the actors moved during the critic warm-up";
  b->update(buf.sample(4, 0.9, rng));
  EXPECT_NE(deterministic_actions(*b, PolicyId::Main), want) << "the actors did not move after the warm-up";
  EXPECT_NE(deterministic_actions(*b, PolicyId::Aux), want);
  // without init_policy the same seed starts elsewhere
  EXPECT_NE(deterministic_actions(*make(algo_yaml("name: tgrl"), 7), PolicyId::Main), want);

  auto msg = [](const std::string& y) -> std::string {
    try {
      make(y);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string p = "init_policy: '" + path + "'";
  EXPECT_NE(msg(algo_yaml("name: rl, init_policy: /nonexistent/policy.pt")).find("does not exist"), std::string::npos);
  const std::string other_net = msg("{name: rl, " + p + ", net: {lstm: 16, obs_embed: 16, action_embed: 8, mlp: [32]}}");
  EXPECT_NE(other_net.find("init_policy"), std::string::npos) << other_net;
  EXPECT_NE(other_net.find("network"), std::string::npos) << other_net;
  EXPECT_NE(msg(algo_yaml("name: rl, " + p + ", log_std_max: 1")).find("log_std"), std::string::npos);
  EXPECT_NE(msg(algo_yaml("name: tsl, loss: supervised, actor_warmup_updates: 5")).find("supervised"),
            std::string::npos);
  EXPECT_NE(msg(algo_yaml("name: rl, actor_warmup_updates: -1")), "");
}
