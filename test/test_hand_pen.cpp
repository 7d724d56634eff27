// The hand_pen task on top of the generated Shadow Hand model: rotation distance, reset,
// determinism, obs layout, rejection of bad actions, drop detection, time limit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "tgrl_envs/hand_pen.hpp"
#include "tgrl_envs/registry.hpp"

using namespace tgrl;
using namespace tgrl::envs;

namespace {

std::array<double, 4> quat(double angle, Eigen::Vector3d axis) {
  Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis.normalized()));
  return {q.w(), q.x(), q.y(), q.z()};
}
std::array<double, 4> mul(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  Eigen::Quaterniond q = Eigen::Quaterniond(a[0], a[1], a[2], a[3]) * Eigen::Quaterniond(b[0], b[1], b[2], b[3]);
  return {q.w(), q.x(), q.y(), q.z()};
}

HandPen& shared_env() {  // compiling the model takes a moment: share one instance
  static HandPen env;
  return env;
}

}  // namespace

TEST(HandPenDistance, KnownQuaternions) {
  const std::array<double, 4> id{1, 0, 0, 0};
  EXPECT_NEAR(HandPen::axis_distance(id, id), 0.0, 1e-12);
  EXPECT_NEAR(HandPen::axis_distance(id, quat(0.3, {1, 0, 0})), 0.3, 1e-9);
  EXPECT_NEAR(HandPen::axis_distance(id, quat(-0.7, {0, 1, 0})), 0.7, 1e-9);
  EXPECT_NEAR(HandPen::axis_distance(id, quat(M_PI, {1, 0, 0})), M_PI, 1e-9);
  // Rotations about the pen's own (z) axis are ignored: the pen is symmetric about it.
  EXPECT_NEAR(HandPen::axis_distance(id, quat(2.0, {0, 0, 1})), 0.0, 1e-9);
  const auto g = quat(0.4, {0, 1, 0});
  EXPECT_NEAR(HandPen::axis_distance(mul(g, quat(1.3, {0, 0, 1})), g), 0.0, 1e-9);
  EXPECT_NEAR(HandPen::axis_distance(mul(quat(0.25, {1, 0, 0}), quat(-2.0, {0, 0, 1})), id), 0.25, 1e-9);
  // The sign of a quaternion does not matter; the distance is symmetric.
  const auto a = quat(0.9, {1, 2, 3}), b = quat(-0.4, {3, -1, 0.5});
  const std::array<double, 4> neg_a{-a[0], -a[1], -a[2], -a[3]};
  EXPECT_NEAR(HandPen::axis_distance(a, b), HandPen::axis_distance(neg_a, b), 1e-12);
  EXPECT_NEAR(HandPen::axis_distance(a, b), HandPen::axis_distance(b, a), 1e-12);
  // Another symmetry axis in the body frame.
  EXPECT_NEAR(HandPen::axis_distance(id, quat(0.5, {1, 0, 0}), {1, 0, 0}), 0.0, 1e-9);
}

TEST(HandPen, ObservationLayoutAndSpecs) {
  HandPen& env = shared_env();
  EXPECT_EQ(env.action_spec().n, 20);
  EXPECT_FALSE(env.action_spec().discrete());
  EXPECT_EQ(env.student_obs_spec().size(), 92 + 24 + 24 + 20 + 4);
  EXPECT_EQ(env.teacher_obs_spec().size(), env.student_obs_spec().size() + 17);
  Observation o = env.reset(1);
  ASSERT_EQ(static_cast<int64_t>(o.student.size()), env.student_obs_spec().size());
  ASSERT_EQ(static_cast<int64_t>(o.teacher.size()), env.teacher_obs_spec().size());
  for (float x : o.teacher) ASSERT_TRUE(std::isfinite(x));
  // The student's goal block equals the teacher's goal block; the teacher's pen pose is the env's
  // (position as the offset from the start in units of 2 cm).
  const int64_t s = env.student_obs_spec().size();
  for (int k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(o.student[s - 4 + k], static_cast<float>(env.goal_quat()[k]));
    EXPECT_FLOAT_EQ(o.teacher[s + 13 + k], static_cast<float>(env.goal_quat()[k]));
    EXPECT_FLOAT_EQ(o.teacher[s + 3 + k], static_cast<float>(env.pen_quat()[k]));
  }
  const mjtNum* pen = env.data()->qpos + env.hand().pen_qpos_adr();
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(o.teacher[s + k], (pen[k] - env.hand().pen_initial_pose()[k]) / 0.02, 1e-4);
}

TEST(HandPen, ResetRestsThePenOnThePalmAndIsDeterministic) {
  HandPen& env = shared_env();
  for (uint64_t seed : {0, 1, 2, 3}) {
    Observation a = env.reset(seed);
    EXPECT_TRUE(env.pen_on_palm()) << "seed " << seed;
    const auto goal_a = env.goal_quat();
    Observation b = env.reset(seed);
    EXPECT_EQ(a.student, b.student);
    EXPECT_EQ(a.teacher, b.teacher);
    EXPECT_EQ(goal_a, env.goal_quat());
  }
  env.reset(10);
  const auto g10 = env.goal_quat();
  env.reset(11);
  EXPECT_NE(g10, env.goal_quat());
}

TEST(HandPen, SameSeedAndActionsGiveTheSameEpisode) {
  HandPen& env = shared_env();
  auto rollout = [&] {
    env.reset(5);
    std::mt19937_64 rng(3);
    std::vector<float> trace;
    for (int t = 0; t < 15; ++t) {
      Vec a(20);
      for (auto& x : a) x = static_cast<float>((rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0);
      StepResult r = env.step(a);
      trace.push_back(static_cast<float>(r.reward));
      trace.insert(trace.end(), r.obs.teacher.begin(), r.obs.teacher.end());
    }
    return trace;
  };
  EXPECT_EQ(rollout(), rollout());
}

TEST(HandPen, BadActionsAreRejectedWithoutSimulating) {
  HandPen& env = shared_env();
  env.reset(2);
  const mjModel* m = env.hand().model();
  std::vector<double> before(env.data()->qpos, env.data()->qpos + m->nq);
  Vec nan_action(20, 0.0f);
  nan_action[3] = std::nanf("");
  EXPECT_THROW(env.step(nan_action), InvalidInput);
  Vec big(20, 0.0f);
  big[0] = 1.5f;
  EXPECT_THROW(env.step(big), InvalidInput);
  EXPECT_THROW(env.step(Vec(19, 0.0f)), InvalidInput);
  std::vector<double> after(env.data()->qpos, env.data()->qpos + m->nq);
  EXPECT_EQ(before, after);
  EXPECT_EQ(env.steps(), 0);
  EXPECT_NO_THROW(env.step(Vec(20, 0.0f)));
}

TEST(HandPen, RewardIsMinusDistanceAndEpisodesEndAtTheTimeLimit) {
  HandPenConfig cfg;
  cfg.max_steps = 7;
  HandPen env(cfg);
  env.reset(4);
  for (int t = 1; t <= 7; ++t) {
    StepResult r = env.step(Vec(20, 0.0f));
    EXPECT_NEAR(r.reward, -env.distance(), 1e-9);
    EXPECT_EQ(r.success, env.distance() < cfg.success_threshold);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, t == 7);
  }
  EXPECT_THROW(env.step(Vec(20, 0.0f)), std::logic_error);
}

TEST(HandPen, ADroppedPenTerminatesAndIsFlagged) {
  HandPen& env = shared_env();
  env.reset(6);
  mjData* d = env.mutable_data();
  const int adr = env.hand().pen_qpos_adr();
  d->qpos[adr + 2] -= 0.3;  // teleport the pen well below the palm
  mj_forward(env.hand().model(), d);
  StepResult r = env.step(Vec(20, 0.0f));
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.success);
  EXPECT_NEAR(r.reward, -env.distance() - env.config().drop_penalty, 1e-9);
  bool flagged = false;
  for (auto& [k, v] : env.episode_info()) flagged |= (k == "dropped" && v == 1.0);
  EXPECT_TRUE(flagged);
}

TEST(HandPen, PrivilegedGoalSpaceRecomputesTheEnvsReward) {
  HandPenConfig cfg;
  cfg.privileged = true;
  cfg.max_steps = 6;
  HandPen env(cfg);
  const GoalSpace g = env.goal_space();
  ASSERT_TRUE(g.valid());
  ASSERT_EQ(g.goal_offsets.size(), 2u);  // the student part's goal and the privileged one
  Observation o = env.reset(9);
  const auto goal = env.goal_quat();
  for (int64_t off : g.goal_offsets)
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(o.student[off + k], static_cast<float>(goal[k]));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (int t = 0; t < 6; ++t) {
    Vec a(20);
    for (auto& x : a) x = u(rng);
    StepResult r = env.step(a);
    const auto q = env.pen_quat();
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(r.obs.student[g.achieved_offset + k], static_cast<float>(q[k]));
    const float* obs = r.obs.student.data();
    EXPECT_NEAR(g.reward(obs + g.achieved_offset, obs + g.goal_offsets[0]), r.reward, 1e-5);
    // Relabelled to the achieved orientation, the distance is 0.
    EXPECT_NEAR(g.reward(obs + g.achieved_offset, obs + g.achieved_offset), 0.0, 1e-6);
  }
  EXPECT_FALSE(shared_env().goal_space().valid());  // touch-only: no pen pose to relabel from
}

TEST(HandPen, AxisFeaturesAreTheRewardsGeometry) {
  HandPenConfig cfg;
  cfg.privileged = true;
  cfg.axis_features = true;
  cfg.max_steps = 5;
  HandPen env(cfg);
  const int64_t base = shared_env().student_obs_spec().size() + HandPen::kPrivilegedSize;
  EXPECT_EQ(env.teacher_obs_spec().size(), base + HandPen::kAxisFeatureSize);
  EXPECT_EQ(env.student_obs_spec().size(), env.teacher_obs_spec().size());  // privileged learner
  // The goal-dependent values would go stale under a relabelled goal quaternion: no goal space.
  EXPECT_FALSE(env.goal_space().valid());
  Observation o = env.reset(4);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  Eigen::Vector3d b0;
  for (int t = 0; t < 5; ++t) {
    const float* f = o.teacher.data() + base;
    const Eigen::Vector3d a(f[0], f[1], f[2]), b(f[3], f[4], f[5]), c(f[6], f[7], f[8]);
    EXPECT_NEAR(a.norm(), 1.0, 1e-5);
    EXPECT_NEAR(b.norm(), 1.0, 1e-5);
    EXPECT_NEAR((a.cross(b) - c).norm(), 0.0, 1e-5);
    EXPECT_NEAR(f[9], a.dot(b), 1e-5);
    // The angle between the two axes is the distance the reward uses.
    EXPECT_NEAR(std::atan2(c.norm(), f[9]), env.distance(), 1e-4);
    // The goal stays put during an episode; the pen's axis moves.
    if (t == 0) b0 = b;
    EXPECT_NEAR((b - b0).norm(), 0.0, 1e-6);
    Vec act(20);
    for (auto& x : act) x = u(rng);
    o = env.step(act).obs;
  }
  // Off (the default): the layout the shipped teachers were trained on.
  EXPECT_EQ(shared_env().teacher_obs_spec().size(), base);
}

TEST(HandPen, GoalKnobBoundsTheInitialDistance) {
  HandPenConfig cfg;
  cfg.goal_max_angle = 0.2;
  HandPen env(cfg);
  for (uint64_t s = 0; s < 10; ++s) {
    env.reset(s);
    EXPECT_LE(env.distance(), 0.2 + 0.1) << "seed " << s;  // + the pen's settling motion
  }
}

TEST(HandPen, RegistryRefusesUnknownKeys) {
  YAML::Node n = YAML::Load("{name: hand_pen, goal_max_angel: 1.0}");
  EXPECT_THROW(make_env(ConfigReader(n, "test.yaml", "env")), ConfigError);
  YAML::Node bad = YAML::Load("{name: hand_pen, touch: pressure}");
  EXPECT_THROW(make_env(ConfigReader(bad, "test.yaml", "env")), ConfigError);
}
