// Lava Crossing and Memory (MiniGrid-style gridworlds with headings), their oracle teachers and
// the shared egocentric-view / path-search helpers.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tgrl_envs/gridworld.hpp"
#include "tgrl_envs/lava_crossing.hpp"
#include "tgrl_envs/memory.hpp"
#include "tgrl_envs/registry.hpp"

using tgrl::Vec;
using tgrl::argmax;
using tgrl::envs::LavaCrossing;
using tgrl::envs::LavaCrossingConfig;
using tgrl::envs::LavaCrossingOracle;
using tgrl::envs::LavaCrossingOracleConfig;
using tgrl::envs::Memory;
using tgrl::envs::MemoryConfig;
using tgrl::envs::MemoryOracle;
using tgrl::envs::MemoryOracleConfig;
namespace grid = tgrl::envs::grid;

namespace {

constexpr float kLeft = 0, kRight = 1, kForward = 2;

std::unique_ptr<tgrl::Env> env_from(const std::string& yaml) {
  return tgrl::envs::make_env(tgrl::ConfigReader(YAML::Load(yaml), "test", "env"));
}

std::unique_ptr<tgrl::Teacher> teacher_from(const tgrl::Env& env, const std::string& yaml) {
  return tgrl::envs::make_teacher(env, tgrl::ConfigReader(YAML::Load(yaml), "test", "teacher"));
}

LavaCrossingConfig lava_vector(int rivers = 10) {
  LavaCrossingConfig c;
  c.obs = LavaCrossingConfig::Obs::Vector;
  c.rivers = rivers;
  return c;
}

// Independent check of the teacher: forward BFS over (x, y, heading) with the environment's own
// rules, written out here. Number of actions from the start to the goal without lava; -1 if none.
int lava_shortest_steps(const LavaCrossing& env) {
  constexpr int S = LavaCrossing::kSize;
  std::vector<int> dist(S * S * 4, -1);
  auto id = [](const grid::Pose& p) { return (p.y * S + p.x) * 4 + p.dir; };
  std::deque<grid::Pose> q{LavaCrossing::kStart};
  dist[id(LavaCrossing::kStart)] = 0;
  while (!q.empty()) {
    const grid::Pose p = q.front();
    q.pop_front();
    if (p.x == LavaCrossing::kGoalX && p.y == LavaCrossing::kGoalY) return dist[id(p)];
    grid::Pose fwd = p;
    if (!LavaCrossing::is_wall(p.x + grid::kDx[p.dir], p.y + grid::kDy[p.dir]))
      fwd.x += grid::kDx[p.dir], fwd.y += grid::kDy[p.dir];
    for (const grid::Pose& n : {grid::Pose{p.x, p.y, (p.dir + 3) % 4}, grid::Pose{p.x, p.y, (p.dir + 1) % 4}, fwd}) {
      if (env.is_lava(n.x, n.y) || dist[id(n)] >= 0) continue;
      dist[id(n)] = dist[id(p)] + 1;
      q.push_back(n);
    }
  }
  return -1;
}

// Cell-level flood fill (4-neighbour) from the start: is the goal reachable without lava?
bool lava_goal_reachable(const LavaCrossing& env) {
  constexpr int S = LavaCrossing::kSize;
  std::vector<bool> seen(S * S, false);
  std::deque<std::pair<int, int>> q{{1, 1}};
  seen[S + 1] = true;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop_front();
    if (x == LavaCrossing::kGoalX && y == LavaCrossing::kGoalY) return true;
    for (int d = 0; d < 4; ++d) {
      const int nx = x + grid::kDx[d], ny = y + grid::kDy[d];
      if (LavaCrossing::is_wall(nx, ny) || env.is_lava(nx, ny) || seen[ny * S + nx]) continue;
      seen[ny * S + nx] = true;
      q.push_back({nx, ny});
    }
  }
  return false;
}

struct Episode {
  double ret = 0.0;
  int steps = 0;
  tgrl::StepResult last;
};

// Runs the teacher's most likely action until the episode ends.
Episode run_teacher(tgrl::Env& env, tgrl::Teacher& teacher, uint64_t seed) {
  Episode e;
  auto obs = env.reset(seed);
  teacher.reset(seed);
  do {
    e.last = env.step({static_cast<float>(argmax(teacher.act(obs.teacher).probs))});
    obs = e.last.obs;
    e.ret += e.last.reward;
    ++e.steps;
  } while (!e.last.terminated && !e.last.truncated);
  return e;
}

// The one-hot cell type at view (col, row) of a 5x5x4 student vector.
int view_type(const Vec& v, int col, int row, int view, int types) {
  int hot = -1;
  for (int t = 0; t < types; ++t)
    if (v[(row * view + col) * types + t] == 1.0f) {
      EXPECT_EQ(hot, -1) << "two hot types";
      hot = t;
    }
  return hot;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Shared helpers

TEST(Gridworld, ViewToWorld) {
  int x = 0, y = 0;
  // Facing north from (5,5): the row above the agent is one cell north; column 4 is 2 east.
  grid::view_to_world({5, 5, 3}, 5, 2, 3, x, y);
  EXPECT_EQ(x, 5);
  EXPECT_EQ(y, 4);
  grid::view_to_world({5, 5, 3}, 5, 4, 4, x, y);
  EXPECT_EQ(x, 7);
  EXPECT_EQ(y, 5);
  // Facing east: ahead is +x, the agent's right is +y (south).
  grid::view_to_world({5, 5, 0}, 5, 4, 0, x, y);
  EXPECT_EQ(x, 9);
  EXPECT_EQ(y, 7);
  // Facing west: ahead is -x, right is north.
  grid::view_to_world({5, 5, 2}, 7, 6, 0, x, y);
  EXPECT_EQ(x, -1);
  EXPECT_EQ(y, 2);
}

TEST(Gridworld, HeadingPathsCountTurns) {
  // A 5x3 corridor: walls around, free cells (1..3, 1), target at (3,1).
  std::vector<grid::Cell> cells(15, grid::Cell::kBlocked);
  cells[1 * 5 + 1] = cells[1 * 5 + 2] = grid::Cell::kFree;
  cells[1 * 5 + 3] = grid::Cell::kTarget;
  grid::HeadingPaths paths(5, 3, cells);
  EXPECT_EQ(paths.distance({1, 1, 0}), 2);           // forward, forward
  EXPECT_EQ(paths.distance({1, 1, 2}), 4);           // turn twice, then two forward
  EXPECT_EQ(paths.distance({1, 1, 3}), 3);           // turn right, two forward
  EXPECT_EQ(paths.best_action({1, 1, 3}), grid::kTurnRight);
  EXPECT_EQ(paths.best_action({1, 1, 1}), grid::kTurnLeft);
  EXPECT_EQ(paths.best_action({1, 1, 2}), grid::kTurnLeft);  // a tie: left before right
  EXPECT_EQ(paths.best_action({2, 1, 0}), grid::kForward);
  EXPECT_EQ(paths.distance({3, 1, 2}), 0);
  EXPECT_EQ(paths.best_action({3, 1, 2}), -1);
}

// ---------------------------------------------------------------------------------------------
// Lava Crossing: dynamics

TEST(LavaCrossing, Specs) {
  LavaCrossing px;
  EXPECT_EQ(px.name(), "lava_crossing");
  EXPECT_EQ(px.student_obs_spec().shape, (std::vector<int64_t>{3, 30, 30}));
  EXPECT_EQ(px.teacher_obs_spec().shape, (std::vector<int64_t>{199}));
  EXPECT_TRUE(px.action_spec().discrete());
  EXPECT_EQ(px.action_spec().n, 3);
  EXPECT_EQ(px.max_steps(), 225);
  const auto obs = px.reset(1);
  EXPECT_EQ(obs.student.size(), 3u * 30 * 30);
  EXPECT_EQ(obs.teacher.size(), 199u);
  EXPECT_EQ(px.pose(), LavaCrossing::kStart);
  LavaCrossing vec(lava_vector());
  EXPECT_EQ(vec.student_obs_spec().shape, (std::vector<int64_t>{100}));
  EXPECT_EQ(vec.reset(1).student.size(), 100u);
}

TEST(LavaCrossing, TurningAndWalls) {
  LavaCrossing env(lava_vector(0));  // no lava
  env.reset(0);
  env.step({kLeft});
  EXPECT_EQ(env.pose(), (grid::Pose{1, 1, 3}));  // east -> north
  auto r = env.step({kForward});                   // into the outer wall: stays
  EXPECT_EQ(env.pose(), (grid::Pose{1, 1, 3}));
  EXPECT_EQ(r.reward, -2.0);
  EXPECT_FALSE(r.terminated || r.truncated);
  env.step({kRight});
  env.step({kRight});
  EXPECT_EQ(env.pose(), (grid::Pose{1, 1, 1}));  // north -> east -> south
  env.step({kForward});
  EXPECT_EQ(env.pose(), (grid::Pose{1, 2, 1}));
  env.step({kLeft});  // south -> east
  env.step({kForward});
  EXPECT_EQ(env.pose(), (grid::Pose{2, 2, 0}));
  EXPECT_EQ(env.steps(), 7);
}

TEST(LavaCrossing, LavaIsTerminal) {
  LavaCrossing env(lava_vector());
  int found = 0;
  for (uint64_t s = 0; s < 200 && found < 5; ++s) {
    env.reset(s);
    if (!env.is_lava(2, 1)) continue;  // the cell ahead of the start
    ++found;
    const auto r = env.step({kForward});
    EXPECT_TRUE(r.terminated);
    EXPECT_FALSE(r.truncated);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.reward, -102.0);  // -2 for the step, -100 for the lava
    EXPECT_EQ(env.episode_info()[0].second, 1.0);
    EXPECT_THROW(env.step({kForward}), std::logic_error);
  }
  EXPECT_EQ(found, 5);
}

TEST(LavaCrossing, GoalIsTerminal) {
  LavaCrossing env(lava_vector(0));
  env.reset(0);
  // No rivers: 12 forward, turn right, 12 forward = 25 actions, the last one onto the goal.
  double ret = 0.0;
  tgrl::StepResult r;
  for (int i = 0; i < 12; ++i) ret += env.step({kForward}).reward;
  ret += env.step({kRight}).reward;
  for (int i = 0; i < 12; ++i) {
    r = env.step({kForward});
    ret += r.reward;
    EXPECT_EQ(r.terminated, i == 11);
  }
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reward, 98.0);
  EXPECT_EQ(ret, -2.0 * 25 + 100.0);
}

TEST(LavaCrossing, TimeLimitTruncates) {
  LavaCrossing env(lava_vector());
  env.reset(5);
  for (int i = 1; i <= 225; ++i) {
    const auto r = env.step({kLeft});
    EXPECT_EQ(r.truncated, i == 225) << i;
    EXPECT_FALSE(r.terminated);
  }
  EXPECT_TRUE(env.done());
  EXPECT_THROW(env.step({kLeft}), std::logic_error);
}

TEST(LavaCrossing, InvalidActionsThrow) {
  LavaCrossing env(lava_vector());
  EXPECT_THROW(env.step({kForward}), std::logic_error);  // before reset
  env.reset(0);
  for (const Vec& bad : {Vec{}, Vec{3.0f}, Vec{-1.0f}, Vec{0.5f}, Vec{NAN}, Vec{1.0f, 1.0f}})
    EXPECT_THROW(env.step(bad), tgrl::InvalidInput);
  EXPECT_EQ(env.steps(), 0);
  EXPECT_EQ(env.pose(), LavaCrossing::kStart);
}

// ---------------------------------------------------------------------------------------------
// Lava Crossing: the river generator

TEST(LavaCrossing, RiversAlwaysLeaveAPath) {
  LavaCrossing env(lava_vector());
  for (uint64_t s = 0; s < 2000; ++s) {
    env.reset(s);
    ASSERT_EQ(env.rivers().size(), 10u) << s;
    std::set<std::pair<bool, int>> distinct;
    for (const auto& rv : env.rivers()) {
      ASSERT_TRUE(rv.pos >= 2 && rv.pos <= 12 && rv.pos % 2 == 0) << s;
      distinct.insert({rv.vertical, rv.pos});
      // Exactly one non-lava cell on the river's line, at its gap.
      int open = 0;
      for (int k = 1; k <= LavaCrossing::kInterior; ++k) {
        const int x = rv.vertical ? rv.pos : k, y = rv.vertical ? k : rv.pos;
        if (!env.is_lava(x, y)) {
          ++open;
          EXPECT_EQ(k, rv.gap) << s;
        }
      }
      ASSERT_EQ(open, 1) << "seed " << s;
    }
    ASSERT_EQ(distinct.size(), 10u) << s;
    ASSERT_TRUE(lava_goal_reachable(env)) << "seed " << s;
    ASSERT_FALSE(env.is_lava(1, 1));
    ASSERT_FALSE(env.is_lava(LavaCrossing::kGoalX, LavaCrossing::kGoalY));
  }
}

TEST(LavaCrossing, RiversDeterministicPerSeed) {
  LavaCrossing a(lava_vector()), b(lava_vector());
  std::set<std::vector<float>> maps;
  for (uint64_t s = 0; s < 50; ++s) {
    const auto oa = a.reset(s), ob = b.reset(s);
    EXPECT_EQ(oa.teacher, ob.teacher);
    maps.insert(oa.teacher);
  }
  EXPECT_GT(maps.size(), 45u) << "different seeds give different maps";
  // Pixel noise is part of the episode's randomness too.
  LavaCrossing pa, pb;
  EXPECT_EQ(pa.reset(9).student, pb.reset(9).student);
  EXPECT_EQ(pa.step({kForward}).obs.student, pb.step({kForward}).obs.student);
}

// ---------------------------------------------------------------------------------------------
// Lava Crossing: observations

TEST(LavaCrossing, EgocentricViewHandPlaced) {
  LavaCrossingConfig pc;
  pc.rivers = 0;
  pc.noise = 0.0;
  LavaCrossing env(lava_vector(0)), pix(pc);
  env.reset(0);
  pix.reset(0);
  for (int i = 0; i < 12; ++i) {
    env.step({kForward});
    pix.step({kForward});
  }
  env.step({kRight});
  pix.step({kRight});
  Vec v;
  for (int i = 0; i < 8; ++i) {
    v = env.step({kForward}).obs.student;
    pix.step({kForward});
  }
  ASSERT_EQ(env.pose(), (grid::Pose{13, 9, 1}));  // facing south, the goal 4 cells ahead
  // Facing south, the agent's left is east: columns 0 and 1 are x = 15, 14 (outside, wall).
  for (int row = 0; row < 5; ++row) {
    EXPECT_EQ(view_type(v, 0, row, 5, 4), LavaCrossing::kWall);
    EXPECT_EQ(view_type(v, 1, row, 5, 4), LavaCrossing::kWall);
    EXPECT_EQ(view_type(v, 3, row, 5, 4), LavaCrossing::kFloor);
  }
  EXPECT_EQ(view_type(v, 2, 0, 5, 4), LavaCrossing::kGoal);  // (13, 13): 4 ahead
  EXPECT_EQ(view_type(v, 2, 1, 5, 4), LavaCrossing::kFloor);
  EXPECT_EQ(view_type(v, 2, 4, 5, 4), LavaCrossing::kFloor);  // the agent's own cell

  // The same view as pixels: the goal tile green, the wall tiles grey, the agent red at the
  // bottom centre.
  const Vec img = pix.step({kLeft}).obs.student;  // now facing east: ahead is the wall x = 14
  constexpr int P = LavaCrossing::kViewPixels, kPlane = P * P;
  auto centre = [&](int col, int row) {
    const int i = (row * 6 + 3) * P + col * 6 + 3;
    return std::array<float, 3>{img[i], img[kPlane + i], img[2 * kPlane + i]};
  };
  EXPECT_EQ(centre(2, 3), (std::array<float, 3>{0.5f, 0.5f, 0.5f}));  // one ahead: wall
  EXPECT_EQ(centre(2, 4), (std::array<float, 3>{1.0f, 0.0f, 0.0f}));  // the agent
  EXPECT_EQ(centre(4, 4), (std::array<float, 3>{0.0f, 0.0f, 0.0f}));  // (13, 11): 2 to the right
  LavaCrossing turned(pc);
  // At the start facing east: the view's right side is south, the left side is the north wall.
  const Vec s = turned.reset(0).student;
  auto pixel_at = [&](const Vec& im, int col, int row) {
    const int i = (row * 6 + 3) * P + col * 6 + 3;
    return std::array<float, 3>{im[i], im[kPlane + i], im[2 * kPlane + i]};
  };
  EXPECT_EQ(pixel_at(s, 0, 4), (std::array<float, 3>{0.5f, 0.5f, 0.5f}));  // (1, -1)
  EXPECT_EQ(pixel_at(s, 1, 4), (std::array<float, 3>{0.5f, 0.5f, 0.5f}));  // (1, 0)
  EXPECT_EQ(pixel_at(s, 3, 4), (std::array<float, 3>{0.0f, 0.0f, 0.0f}));  // (1, 2)
}

TEST(LavaCrossing, ViewShowsLava) {
  LavaCrossing env(lava_vector());
  for (uint64_t s = 0; s < 20; ++s) {
    const Vec v = env.reset(s).student;
    // At the start facing east, view (col 2, row 3) is (2, 1) and (col 3, row 2) is (3, 2).
    EXPECT_EQ(view_type(v, 2, 3, 5, 4) == LavaCrossing::kLava, env.is_lava(2, 1)) << s;
    EXPECT_EQ(view_type(v, 3, 2, 5, 4) == LavaCrossing::kLava, env.is_lava(3, 2)) << s;
  }
}

TEST(LavaCrossing, TeacherObservationLayout) {
  LavaCrossing env(lava_vector());
  const Vec t = env.reset(4).teacher;
  EXPECT_EQ(t[LavaCrossing::kTeacherX + 0], 1.0f);
  EXPECT_EQ(t[LavaCrossing::kTeacherY + 0], 1.0f);
  EXPECT_EQ(t[LavaCrossing::kTeacherDir + 0], 1.0f);
  float sum = 0.0f;
  for (int i = 0; i < LavaCrossing::kTeacherLava; ++i) sum += t[i];
  EXPECT_EQ(sum, 3.0f);
  for (int y = 1; y <= 13; ++y)
    for (int x = 1; x <= 13; ++x)
      EXPECT_EQ(t[LavaCrossing::kTeacherLava + (y - 1) * 13 + (x - 1)], env.is_lava(x, y) ? 1.0f : 0.0f);
}

TEST(LavaCrossing, PixelNoiseClipped) {
  LavaCrossing env;  // noise 0.05
  const Vec img = env.reset(2).student;
  LavaCrossingConfig c;
  c.noise = 0.0;
  LavaCrossing clean(c);
  const Vec ref = clean.reset(2).student;
  int differ = 0;
  for (size_t i = 0; i < img.size(); ++i) {
    EXPECT_TRUE(img[i] >= 0.0f && img[i] <= 1.0f);
    differ += std::abs(img[i] - ref[i]) > 1e-6f;
    EXPECT_LT(std::abs(img[i] - ref[i]), 0.4f);
  }
  EXPECT_GT(differ, static_cast<int>(img.size()) / 4);
}

TEST(LavaCrossing, RenderRgb) {
  LavaCrossing env;
  env.reset(0);
  std::vector<uint8_t> rgb;
  int w = 0, h = 0;
  env.render_rgb(rgb, w, h);
  EXPECT_EQ(w, 90);
  EXPECT_EQ(h, 90);
  ASSERT_EQ(rgb.size(), 3u * 90 * 90);
  const size_t goal = 3 * ((13 * 6 + 3) * 90 + 13 * 6 + 3);
  EXPECT_EQ(rgb[goal], 0);
  EXPECT_EQ(rgb[goal + 1], 255);
  env.render_view_rgb(rgb, w, h);
  EXPECT_EQ(w, 30);
  EXPECT_EQ(rgb.size(), 3u * 30 * 30);
}

// ---------------------------------------------------------------------------------------------
// Lava Crossing: the oracle

TEST(LavaCrossingOracle, ShortestPathOnManySeeds) {
  LavaCrossing env(lava_vector());
  LavaCrossingOracle teacher;
  for (uint64_t s = 0; s < 300; ++s) {
    env.reset(s);
    const int best = lava_shortest_steps(env);
    ASSERT_GT(best, 0) << s;
    const Episode e = run_teacher(env, teacher, s);
    ASSERT_TRUE(e.last.success) << "seed " << s;
    ASSERT_EQ(e.steps, best) << "seed " << s;
    EXPECT_EQ(e.ret, -2.0 * best + 100.0);
  }
}

TEST(LavaCrossingOracle, OneHotAndUniformWhenTerminal) {
  LavaCrossing env(lava_vector());
  LavaCrossingOracle teacher;
  auto obs = env.reset(3);
  teacher.reset(3);
  const auto d = teacher.act(obs.teacher);
  ASSERT_EQ(d.probs.size(), 3u);
  EXPECT_EQ(std::count(d.probs.begin(), d.probs.end(), 1.0f), 1);
  EXPECT_EQ(std::count(d.probs.begin(), d.probs.end(), 0.0f), 2);
  // A pose on the goal is terminal: uniform.
  Vec t = obs.teacher;
  std::fill(t.begin(), t.begin() + LavaCrossing::kTeacherLava, 0.0f);
  t[LavaCrossing::kTeacherX + 12] = t[LavaCrossing::kTeacherY + 12] = t[LavaCrossing::kTeacherDir] = 1.0f;
  for (float p : teacher.act(t).probs) EXPECT_FLOAT_EQ(p, 1.0f / 3.0f);
}

TEST(LavaCrossingOracle, RejectsMalformedObservations) {
  LavaCrossing env(lava_vector());
  LavaCrossingOracle teacher;
  const Vec good = env.reset(0).teacher;
  EXPECT_THROW(teacher.act(Vec(198, 0.0f)), tgrl::InvalidInput);
  Vec v = good;
  v[0] = NAN;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[1] = 1.0f;  // two x entries hot
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[LavaCrossing::kTeacherDir] = 0.0f;  // no heading
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[LavaCrossing::kTeacherLava + 5] = 0.5f;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  EXPECT_NO_THROW(teacher.act(good));
}

TEST(LavaCrossingOracle, SuboptimalSuccessRate) {
  // 2000 episodes: the binomial standard error is at most 0.011, so 0.04 is > 3.5 sigma.
  for (double p : {0.8, 0.4}) {
    auto env = env_from("{name: lava_crossing, obs: vector}");
    auto teacher = teacher_from(*env, "{name: oracle, success_rate: " + std::to_string(p) + "}");
    const int n = 2000;
    int successes = 0;
    for (int ep = 0; ep < n; ++ep) {
      const Episode e = run_teacher(*env, *teacher, 5000 + static_cast<uint64_t>(ep));
      ASSERT_TRUE(e.last.terminated) << "the committed teacher ends in lava, never by the time limit";
      successes += e.last.success;
    }
    EXPECT_NEAR(static_cast<double>(successes) / n, p, 0.04) << "success_rate " << p;
  }
  LavaCrossing env(lava_vector());
  LavaCrossingOracleConfig never;
  never.success_rate = 0.0;
  LavaCrossingOracle bad(never);
  for (uint64_t s = 0; s < 50; ++s) {
    const Episode e = run_teacher(env, bad, s);
    EXPECT_FALSE(e.last.success);
    EXPECT_EQ(env.episode_info()[0].second, 1.0);  // in the lava
  }
}

TEST(LavaCrossingOracle, SlipLabelsAreTheOracleMixedWithTheLavaStep) {
  // Along oracle episodes the slip teacher's label is the oracle's one-hot with mass `slip` moved
  // to the first step toward the nearest lava, whenever that is a different action.
  LavaCrossing env(lava_vector());
  LavaCrossingOracle oracle;
  LavaCrossingOracleConfig sc;
  sc.slip = 0.25;
  LavaCrossingOracle slipping(sc);
  int mixed = 0, labels = 0;
  for (uint64_t s = 0; s < 40; ++s) {
    auto obs = env.reset(s);
    oracle.reset(s);
    slipping.reset(s);
    tgrl::StepResult r;
    do {
      const auto o = oracle.act(obs.teacher).probs, d = slipping.act(obs.teacher).probs;
      ASSERT_EQ(d.size(), 3u);
      EXPECT_NEAR(d[0] + d[1] + d[2], 1.0f, 1e-6f);
      const int a = argmax(o);
      ASSERT_EQ(argmax(d), a) << "the slip never changes the most likely action";
      if (d[a] != 1.0f) {
        EXPECT_FLOAT_EQ(d[a], 0.75f);
        EXPECT_EQ(std::count(d.begin(), d.end(), 0.25f), 1);
        ++mixed;
      }
      ++labels;
      r = env.step({static_cast<float>(a)});
      obs = r.obs;
    } while (!r.terminated && !r.truncated);
    EXPECT_TRUE(r.success);
  }
  EXPECT_GT(mixed, labels / 10) << "most paths pass lava: many labels are mixed";
  EXPECT_LT(mixed, labels);
}

TEST(LavaCrossingOracle, SlipTeacherSampledFailsInLava) {
  // Acted out by sampling its labels, the slip teacher's success falls with slip (0.04 and 0.12 are
  // the configs' 80% and 40% teachers: tgrl_teacher_eval measures 0.81 and 0.40 over 4000
  // episodes); every failure is a step into lava, none the time limit.
  auto success = [](double slip) {
    auto env = env_from("{name: lava_crossing, obs: vector}");
    auto teacher = teacher_from(*env, "{name: oracle, slip: " + std::to_string(slip) + "}");
    std::mt19937_64 rng(11);
    int successes = 0;
    const int n = 1000;
    for (int ep = 0; ep < n; ++ep) {
      auto obs = env->reset(9000 + static_cast<uint64_t>(ep));
      teacher->reset(9000 + static_cast<uint64_t>(ep));
      tgrl::StepResult r;
      do {
        const auto d = teacher->act(obs.teacher).probs;
        r = env->step({static_cast<float>(std::discrete_distribution<int>(d.begin(), d.end())(rng))});
        obs = r.obs;
      } while (!r.terminated && !r.truncated);
      EXPECT_FALSE(r.truncated);
      successes += r.success;
    }
    return static_cast<double>(successes) / n;
  };
  EXPECT_EQ(success(0.0), 1.0);
  const double s80 = success(0.04), s40 = success(0.12);
  EXPECT_NEAR(s80, 0.8, 0.06);
  EXPECT_NEAR(s40, 0.4, 0.06);
  EXPECT_GT(s80, s40);
}

TEST(LavaCrossingOracle, MistakesFollowTheStudentsView) {
  // Every pose of 20 maps from which the oracle reaches the goal, grouped by the student's
  // egocentric view: with `mistakes` the label is a one-hot, and in each group either every label
  // is the oracle's or every label is the same fixed action (what the student sees decides).
  LavaCrossing env(lava_vector());
  LavaCrossingOracle oracle;
  LavaCrossingOracleConfig mc;
  mc.mistakes = 0.2;
  LavaCrossingOracle wrong(mc);
  struct Group {
    bool all_oracle = true;
    std::set<int> labels;
  };
  std::map<Vec, Group> groups;
  for (uint64_t s = 0; s < 20; ++s) {
    const Vec base = env.reset(s).teacher;
    for (int y = 1; y <= LavaCrossing::kInterior; ++y)
      for (int x = 1; x <= LavaCrossing::kInterior; ++x)
        for (int dir = 0; dir < 4; ++dir) {
          if (env.is_lava(x, y) || (x == LavaCrossing::kGoalX && y == LavaCrossing::kGoalY)) continue;
          Vec t = base;
          std::fill(t.begin(), t.begin() + LavaCrossing::kTeacherLava, 0.0f);
          t[LavaCrossing::kTeacherX + x - 1] = t[LavaCrossing::kTeacherY + y - 1] = 1.0f;
          t[LavaCrossing::kTeacherDir + dir] = 1.0f;
          const auto o = oracle.act(t).probs;
          if (std::count(o.begin(), o.end(), 1.0f) != 1) continue;  // a pocket cut off from the goal
          const auto d = wrong.act(t).probs;
          ASSERT_EQ(std::count(d.begin(), d.end(), 1.0f), 1);
          const Vec view = grid::view_one_hot(grid::Pose{x, y, dir}, LavaCrossing::kView, LavaCrossing::kCellTypes,
                                              [&](int wx, int wy) { return static_cast<int>(env.cell_type(wx, wy)); });
          Group& g = groups[view];
          g.all_oracle = g.all_oracle && argmax(d) == argmax(o);
          g.labels.insert(argmax(d));
        }
  }
  int mistaken = 0, shared = 0;
  for (const auto& [view, g] : groups) {
    if (g.all_oracle) continue;
    ++mistaken;
    EXPECT_EQ(g.labels.size(), 1u) << "a mistaken view has one fixed label";
    shared += g.labels.size() == 1;
  }
  EXPECT_GT(mistaken, 0);
  // Views whose fixed action happens to be the oracle's in every state count as not mistaken.
  EXPECT_LE(static_cast<double>(mistaken) / groups.size(), 0.2 + 0.03) << groups.size() << " views";
  EXPECT_GE(static_cast<double>(mistaken) / groups.size(), 0.05) << groups.size() << " views";
  EXPECT_EQ(shared, mistaken);
}

TEST(LavaCrossingOracle, MistakesRolledOutFailSometimes) {
  // The configs' "80%" and 40% teachers (tgrl_teacher_eval --argmax over 4000 episodes: 0.74 /
  // 0.43: a common view flips between 0.008 and 0.009, so success moves in steps); the failures
  // mostly loops to the time limit, some lava.
  auto success = [](double m) {
    auto env = env_from("{name: lava_crossing, obs: vector}");
    auto teacher = teacher_from(*env, "{name: oracle, mistakes: " + std::to_string(m) + "}");
    int successes = 0;
    const int n = 1000;
    for (int ep = 0; ep < n; ++ep) successes += run_teacher(*env, *teacher, 9000 + static_cast<uint64_t>(ep)).last.success;
    return static_cast<double>(successes) / n;
  };
  EXPECT_NEAR(success(0.009), 0.74, 0.06);
  EXPECT_NEAR(success(0.04), 0.43, 0.06);
}

TEST(LavaCrossingConfig, ReadThroughMakeEnvAndRefusesBadKeys) {
  auto env = env_from("{name: lava_crossing, obs: vector, rivers: 4, max_steps: 50, noise: 0.0}");
  auto* lava = dynamic_cast<LavaCrossing*>(env.get());
  ASSERT_NE(lava, nullptr);
  EXPECT_EQ(lava->config().rivers, 4);
  EXPECT_EQ(lava->max_steps(), 50);
  lava->reset(0);
  EXPECT_EQ(lava->rivers().size(), 4u);
  EXPECT_THROW(env_from("{name: lava_crossing, rivers: 13}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: lava_crossing, obs: rgb}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: lava_crossing, colour: 1}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, success_rate: 1.5}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, sucess_rate: 0.5}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, slip: 1.0}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, slip: fast}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, mistakes: 1}"), tgrl::ConfigError);
  EXPECT_THROW(LavaCrossingOracle(LavaCrossingOracleConfig{1.0, -0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(LavaCrossingOracle(LavaCrossingOracleConfig{1.0, 0.0, 1.0}), std::invalid_argument);
  EXPECT_NE(teacher_from(*env, "{name: oracle}"), nullptr);
  EXPECT_EQ(teacher_from(*env, "{name: none}"), nullptr);
}

// ---------------------------------------------------------------------------------------------
// Memory

namespace {

MemoryConfig memory_vector() {
  MemoryConfig c;
  c.obs = MemoryConfig::Obs::Vector;
  return c;
}

// Independent forward BFS over (x, y, heading) with Memory's rules: actions from the current
// pose to the success cell, never through the failure cell.
int memory_shortest_steps(const Memory& env) {
  constexpr int S = Memory::kSize;
  std::vector<int> dist(S * S * 4, -1);
  auto id = [](const grid::Pose& p) { return (p.y * S + p.x) * 4 + p.dir; };
  std::deque<grid::Pose> q{env.pose()};
  dist[id(env.pose())] = 0;
  while (!q.empty()) {
    const grid::Pose p = q.front();
    q.pop_front();
    if (p.x == Memory::kSplitX && p.y == env.success_y()) return dist[id(p)];
    if (p.x == Memory::kSplitX && (p.y == Memory::kTopCellY || p.y == Memory::kBottomCellY)) continue;
    grid::Pose fwd = p;
    if (env.cell_type(p.x + grid::kDx[p.dir], p.y + grid::kDy[p.dir]) == Memory::kFloor)
      fwd.x += grid::kDx[p.dir], fwd.y += grid::kDy[p.dir];
    for (const grid::Pose& n : {grid::Pose{p.x, p.y, (p.dir + 3) % 4}, grid::Pose{p.x, p.y, (p.dir + 1) % 4}, fwd}) {
      if (dist[id(n)] >= 0) continue;
      dist[id(n)] = dist[id(p)] + 1;
      q.push_back(n);
    }
  }
  return -1;
}

// Number of key and ball cells in a 7x7x4 vector view.
int objects_in_view(const Vec& v) {
  int n = 0;
  for (int c = 0; c < 49; ++c) n += v[c * 4 + Memory::kKeyCell] == 1.0f || v[c * 4 + Memory::kBallCell] == 1.0f;
  return n;
}

}  // namespace

TEST(Memory, Specs) {
  Memory px;
  EXPECT_EQ(px.name(), "memory");
  EXPECT_EQ(px.student_obs_spec().shape, (std::vector<int64_t>{3, 42, 42}));
  EXPECT_EQ(px.teacher_obs_spec().shape, (std::vector<int64_t>{26}));
  EXPECT_EQ(px.action_spec().n, 3);
  EXPECT_EQ(px.max_steps(), 121);
  const auto obs = px.reset(0);
  EXPECT_EQ(obs.student.size(), 3u * 42 * 42);
  EXPECT_EQ(obs.teacher.size(), 26u);
  Memory vec(memory_vector());
  EXPECT_EQ(vec.student_obs_spec().shape, (std::vector<int64_t>{196}));
  EXPECT_EQ(vec.reset(0).student.size(), 196u);
  // The map: start room, hallway, corridor.
  EXPECT_FALSE(Memory::is_wall(4, 5));
  EXPECT_TRUE(Memory::is_wall(4, 4));
  EXPECT_TRUE(Memory::is_wall(8, 4));
  EXPECT_FALSE(Memory::is_wall(9, 4));
  EXPECT_TRUE(Memory::is_wall(9, 2));
  EXPECT_TRUE(Memory::is_wall(-1, 5));
}

TEST(Memory, ResetDistribution) {
  Memory env(memory_vector());
  std::set<int> xs;
  int key_cue = 0, key_top = 0;
  const int n = 2000;
  for (int s = 0; s < n; ++s) {
    env.reset(static_cast<uint64_t>(s));
    const grid::Pose p = env.pose();
    ASSERT_TRUE(p.x >= 1 && p.x <= 8);
    ASSERT_EQ(p.y, 5);
    ASSERT_EQ(p.dir, 0);
    xs.insert(p.x);
    key_cue += env.cue() == Memory::kKey;
    key_top += env.top_object() == Memory::kKey;
    ASSERT_EQ(env.success_y(), env.cue() == env.top_object() ? 4 : 6);
  }
  EXPECT_EQ(xs.size(), 8u);
  // Binomial standard error 0.011: 0.04 is > 3.5 sigma.
  EXPECT_NEAR(key_cue / double(n), 0.5, 0.04);
  EXPECT_NEAR(key_top / double(n), 0.5, 0.04);
}

TEST(Memory, WallsAndObjectsBlock) {
  Memory env(memory_vector());
  env.reset(0);
  env.set_pose({6, 5, 3});  // hallway, facing north: wall
  env.step({kForward});
  EXPECT_EQ(env.pose(), (grid::Pose{6, 5, 3}));
  env.set_pose({1, 5, 3});  // below the cue, facing it: the object blocks
  auto r = env.step({kForward});
  EXPECT_EQ(env.pose(), (grid::Pose{1, 5, 3}));
  EXPECT_EQ(r.reward, -2.0);
  env.step({kRight});
  env.step({kForward});
  EXPECT_EQ(env.pose(), (grid::Pose{2, 5, 0}));
  env.set_pose({8, 5, 0});
  env.step({kForward});
  env.step({kForward});  // (10, 5) is the outer wall
  EXPECT_EQ(env.pose(), (grid::Pose{9, 5, 0}));
  EXPECT_THROW(env.set_pose({9, 4, 0}), std::invalid_argument);  // a terminal cell
  EXPECT_THROW(env.set_pose({1, 4, 0}), std::invalid_argument);  // the cue
  EXPECT_THROW(env.set_pose({4, 4, 0}), std::invalid_argument);  // a wall
}

TEST(Memory, RewardOnBothCells) {
  Memory env(memory_vector());
  int seen[2] = {0, 0};  // successes, failures
  for (uint64_t s = 0; s < 40; ++s) {
    for (int go_top = 0; go_top < 2; ++go_top) {
      env.reset(s);
      const int x0 = env.pose().x;
      double ret = 0.0;
      tgrl::StepResult r;
      for (int x = x0; x < 9; ++x) {
        r = env.step({kForward});
        ret += r.reward;
        ASSERT_EQ(r.reward, -2.0);
      }
      ret += env.step({go_top ? kLeft : kRight}).reward;
      r = env.step({kForward});
      ret += r.reward;
      ASSERT_TRUE(r.terminated);
      ASSERT_FALSE(r.truncated);
      const bool right_cell = (go_top ? 4 : 6) == env.success_y();
      EXPECT_EQ(r.success, right_cell);
      EXPECT_EQ(r.reward, right_cell ? 20.0 : -20.0);  // instead of the step cost
      EXPECT_EQ(ret, -2.0 * (9 - x0 + 1) + r.reward);
      ++seen[right_cell ? 0 : 1];
      EXPECT_THROW(env.step({kForward}), std::logic_error);
    }
  }
  EXPECT_EQ(seen[0], 40);
  EXPECT_EQ(seen[1], 40);
}

TEST(Memory, TimeLimitTruncates) {
  Memory env(memory_vector());
  env.reset(1);
  for (int i = 1; i <= 121; ++i) {
    const auto r = env.step({kRight});
    EXPECT_EQ(r.truncated, i == 121) << i;
    EXPECT_FALSE(r.terminated);
  }
  EXPECT_THROW(env.step({kRight}), std::logic_error);
  env.reset(1);
  for (const Vec& bad : {Vec{}, Vec{3.0f}, Vec{-1.0f}, Vec{1.5f}, Vec{NAN}, Vec{0.0f, 1.0f}})
    EXPECT_THROW(env.step(bad), tgrl::InvalidInput);
  EXPECT_EQ(env.steps(), 0);
}

TEST(Memory, CueVisibleOnlyInView) {
  Memory env(memory_vector());
  for (uint64_t s = 0; s < 8; ++s) {
    env.reset(s);
    const bool seen_at_start = env.pose().x == 1;  // facing east from (1,5) the cue is on the left
    EXPECT_EQ(env.saw_cue(), seen_at_start);
    const int cue_type = env.cue() == Memory::kKey ? Memory::kKeyCell : Memory::kBallCell;
    // At the hallway end facing west the cue (7 cells ahead) is out of view; the split is behind.
    env.set_pose({8, 5, 1});
    Vec v = env.step({kRight}).obs.student;  // south -> west
    ASSERT_EQ(env.pose(), (grid::Pose{8, 5, 2}));
    EXPECT_EQ(objects_in_view(v), 0) << "cue and split both out of view";
    EXPECT_EQ(env.saw_cue(), seen_at_start);
    // One step west: the cue is 6 ahead and 1 to the right (north): view column 4, row 0.
    v = env.step({kForward}).obs.student;
    ASSERT_EQ(env.pose(), (grid::Pose{7, 5, 2}));
    EXPECT_EQ(view_type(v, 4, 0, 7, 4), cue_type);
    EXPECT_EQ(objects_in_view(v), 1);
    EXPECT_TRUE(env.saw_cue());
    EXPECT_EQ(env.episode_info()[0].second, 1.0);
    // Facing east at (8, 5): both split objects, one ahead and two to each side.
    env.set_pose({8, 5, 3});
    v = env.step({kRight}).obs.student;  // north -> east
    const int top_type = env.top_object() == Memory::kKey ? Memory::kKeyCell : Memory::kBallCell;
    EXPECT_EQ(view_type(v, 1, 5, 7, 4), top_type);      // (9, 3): 1 ahead, 2 left (north)
    EXPECT_EQ(view_type(v, 5, 5, 7, 4), 5 - top_type);  // (9, 7): the other kind
    EXPECT_EQ(view_type(v, 3, 4, 7, 4), Memory::kWall); // (10, 5)
    EXPECT_EQ(view_type(v, 3, 6, 7, 4), Memory::kFloor); // the agent's own cell
    EXPECT_EQ(objects_in_view(v), 2);
  }
  // The pixel view shows the cue in the key / ball colour.
  Memory pix;
  pix.reset(0);
  pix.set_pose({7, 5, 2});
  std::vector<uint8_t> rgb;
  int w = 0, h = 0;
  pix.render_view_rgb(rgb, w, h);
  ASSERT_EQ(w, 42);
  const size_t at = 3 * ((0 * 6 + 3) * 42 + 4 * 6 + 3);  // view column 4, row 0
  const bool key = pix.cue() == Memory::kKey;
  EXPECT_EQ(rgb[at], key ? 255 : 0);  // key yellow (255, 255, 0), ball (0, 102, 255)
  EXPECT_EQ(rgb[at + 2], key ? 0 : 255);
  pix.render_rgb(rgb, w, h);
  EXPECT_EQ(w, 66);
}

TEST(MemoryOracle, ShortestPathOnManySeeds) {
  Memory env(memory_vector());
  MemoryOracle teacher;
  for (uint64_t s = 0; s < 200; ++s) {
    env.reset(s);
    const int best = memory_shortest_steps(env);
    ASSERT_EQ(best, 9 - env.pose().x + 2) << "east to the corridor, one turn, one step";
    const Episode e = run_teacher(env, teacher, s);
    ASSERT_TRUE(e.last.success) << s;
    ASSERT_EQ(e.steps, best) << s;
    EXPECT_EQ(e.ret, -2.0 * (best - 1) + 20.0);
  }
  // From a pose off the usual route (the start room, facing west) too.
  for (uint64_t s = 0; s < 20; ++s) {
    env.reset(s);
    env.set_pose({2, 6, 1});
    auto obs = env.step({kRight}).obs;  // south -> west at (2, 6)
    const int best = memory_shortest_steps(env);
    teacher.reset(s);
    tgrl::StepResult r;
    int steps = 0;
    do {
      r = env.step({static_cast<float>(argmax(teacher.act(obs.teacher).probs))});
      obs = r.obs;
      ++steps;
    } while (!r.terminated && !r.truncated);
    EXPECT_TRUE(r.success);
    EXPECT_EQ(steps, best) << s;
  }
}

TEST(MemoryOracle, RejectsMalformedObservationsAndUniformWhenTerminal) {
  Memory env(memory_vector());
  MemoryOracle teacher;
  const Vec good = env.reset(0).teacher;
  EXPECT_NO_THROW(teacher.act(good));
  EXPECT_THROW(teacher.act(Vec(25, 0.0f)), tgrl::InvalidInput);
  Vec v = good;
  v[Memory::kTeacherCue] = v[Memory::kTeacherCue + 1] = 1.0f;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[Memory::kTeacherTop] = v[Memory::kTeacherTop + 1] = 0.0f;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[Memory::kTeacherDir] = NAN;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  // The agent inside a wall: (4, 4).
  v = Vec(26, 0.0f);
  v[Memory::kTeacherX + 3] = v[Memory::kTeacherY + 3] = v[Memory::kTeacherDir] = 1.0f;
  v[Memory::kTeacherCue] = v[Memory::kTeacherTop] = 1.0f;
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  // On a terminal cell (9, 4): uniform.
  v[Memory::kTeacherX + 3] = v[Memory::kTeacherY + 3] = 0.0f;
  v[Memory::kTeacherX + 8] = v[Memory::kTeacherY + 3] = 1.0f;
  for (float p : teacher.act(v).probs) EXPECT_FLOAT_EQ(p, 1.0f / 3.0f);
}

TEST(MemoryOracle, SuboptimalSuccessRate) {
  // 2000 episodes: binomial standard error <= 0.011, tolerance 0.04 (> 3.5 sigma).
  for (double p : {0.8, 0.4}) {
    auto env = env_from("{name: memory, obs: vector}");
    auto teacher = teacher_from(*env, "{name: oracle, success_rate: " + std::to_string(p) + "}");
    const int n = 2000;
    int successes = 0;
    for (int ep = 0; ep < n; ++ep) {
      const Episode e = run_teacher(*env, *teacher, 7000 + static_cast<uint64_t>(ep));
      ASSERT_TRUE(e.last.terminated);
      successes += e.last.success;
    }
    EXPECT_NEAR(static_cast<double>(successes) / n, p, 0.04) << "success_rate " << p;
  }
}

TEST(MemoryConfig, ReadThroughMakeEnvAndRefusesBadKeys) {
  auto env = env_from("{name: memory, obs: vector, max_steps: 60, noise: 0.1}");
  auto* mem = dynamic_cast<Memory*>(env.get());
  ASSERT_NE(mem, nullptr);
  EXPECT_EQ(mem->max_steps(), 60);
  EXPECT_EQ(mem->student_obs_spec().shape, (std::vector<int64_t>{196}));
  EXPECT_THROW(env_from("{name: memory, max_steps: 0}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: memory, rivers: 3}"), tgrl::ConfigError);
  EXPECT_THROW(teacher_from(*env, "{name: oracle, success_rate: -0.1}"), tgrl::ConfigError);
  EXPECT_NE(teacher_from(*env, "{name: oracle}"), nullptr);
  EXPECT_THROW(teacher_from(*env, "{name: lava}"), tgrl::ConfigError);
}
