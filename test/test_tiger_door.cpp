// Tiger Door environment, its oracle teacher, the env/teacher registries and PNG output.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "tgrl_envs/png.hpp"
#include "tgrl_envs/registry.hpp"
#include "tgrl_envs/tiger_door.hpp"

using tgrl::Vec;
using tgrl::argmax;
using tgrl::envs::GridCell;
using tgrl::envs::TigerDoor;
using tgrl::envs::TigerDoorConfig;
using tgrl::envs::TigerDoorOracle;

namespace {

constexpr float kUp = 0, kRight = 1, kDown = 2, kLeft = 3;
// Shortest paths from the start (1,1) to door 0 (5,2) and door 1 (5,4).
const std::vector<float> kToDoor[2] = {
    {kDown, kDown, kRight, kRight, kUp, kRight, kRight},
    {kDown, kDown, kRight, kRight, kDown, kRight, kRight},
};
// Start -> button (1,4), then back up and on to door 0 or door 1.
const std::vector<float> kViaButton[2] = {
    {kDown, kDown, kDown, kUp, kRight, kRight, kUp, kRight, kRight},
    {kDown, kDown, kDown, kUp, kRight, kRight, kDown, kRight, kRight},
};

std::unique_ptr<tgrl::Env> env_from(const std::string& yaml) {
  return tgrl::envs::make_env(tgrl::ConfigReader(YAML::Load(yaml), "test", "env"));
}

TigerDoorConfig vector_config() {
  TigerDoorConfig c;
  c.obs = TigerDoorConfig::Obs::Vector;
  return c;
}

TigerDoorConfig noiseless_pixels() {
  TigerDoorConfig c;
  c.noise = 0.0;
  return c;
}

// The first seed >= 0 whose episode has door `goal` as the goal.
uint64_t seed_with_goal(int goal) {
  TigerDoor env;
  for (uint64_t s = 0;; ++s) {
    env.reset(s);
    if (env.goal_index() == goal) return s;
  }
}

struct Rollout {
  double ret = 0.0;
  int steps = 0;
  tgrl::StepResult last;
};

Rollout run(TigerDoor& env, const std::vector<float>& actions) {
  Rollout r;
  for (float a : actions) {
    r.last = env.step({a});
    r.ret += r.last.reward;
    ++r.steps;
  }
  return r;
}

// Channel values of pixel (px, py) of a CHW 3x42x42 image.
std::array<float, 3> pixel(const Vec& img, int px, int py) {
  constexpr int kPlane = TigerDoor::kPixels * TigerDoor::kPixels;
  const int i = py * TigerDoor::kPixels + px;
  return {img[i], img[kPlane + i], img[2 * kPlane + i]};
}

// The centre pixel of cell c.
std::array<float, 3> tile_centre(const Vec& img, GridCell c) {
  return pixel(img, c.x * TigerDoor::kTile + TigerDoor::kTile / 2, c.y * TigerDoor::kTile + TigerDoor::kTile / 2);
}

void expect_colour(const std::array<float, 3>& got, float r, float g, float b, const char* what) {
  EXPECT_FLOAT_EQ(got[0], r) << what;
  EXPECT_FLOAT_EQ(got[1], g) << what;
  EXPECT_FLOAT_EQ(got[2], b) << what;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Dynamics and rewards

TEST(TigerDoor, Specs) {
  TigerDoor pixels;
  EXPECT_EQ(pixels.name(), "tiger_door");
  EXPECT_EQ(pixels.student_obs_spec().shape, (std::vector<int64_t>{3, 42, 42}));
  EXPECT_EQ(pixels.teacher_obs_spec().shape, (std::vector<int64_t>{30}));
  EXPECT_TRUE(pixels.action_spec().discrete());
  EXPECT_EQ(pixels.action_spec().n, 4);
  EXPECT_EQ(pixels.max_steps(), 100);
  TigerDoor vec(vector_config());
  EXPECT_EQ(vec.student_obs_spec().shape, (std::vector<int64_t>{30}));

  const auto obs = pixels.reset(3);
  EXPECT_EQ(obs.student.size(), 3u * 42 * 42);
  EXPECT_EQ(obs.teacher.size(), 30u);
  EXPECT_EQ(pixels.agent(), TigerDoor::kStart);
  EXPECT_FALSE(pixels.lit());
}

TEST(TigerDoor, StraightPathReturn) {
  for (int goal = 0; goal < 2; ++goal) {
    for (int door = 0; door < 2; ++door) {
      TigerDoor env;
      env.reset(seed_with_goal(goal));
      ASSERT_EQ(env.goal_index(), goal);
      double ret = 0.0;
      for (size_t i = 0; i < kToDoor[door].size(); ++i) {
        const auto r = env.step({kToDoor[door][i]});
        ret += r.reward;
        const bool last = i + 1 == kToDoor[door].size();
        EXPECT_EQ(r.terminated, last) << "step " << i;
        EXPECT_FALSE(r.truncated);
        if (last) {
          EXPECT_EQ(r.success, door == goal);
          EXPECT_EQ(r.reward, door == goal ? 98.0 : -102.0);
        } else {
          EXPECT_EQ(r.reward, -2.0);
        }
      }
      EXPECT_EQ(env.steps(), 7);
      EXPECT_EQ(env.agent(), TigerDoor::kDoors[door]);
      EXPECT_DOUBLE_EQ(ret, door == goal ? 86.0 : -114.0);
      EXPECT_TRUE(env.done());
      EXPECT_FALSE(env.lit());
      EXPECT_THROW(env.step({kUp}), std::logic_error);
    }
  }
}

TEST(TigerDoor, ViaButtonReturn) {
  for (int goal = 0; goal < 2; ++goal) {
    TigerDoor env;
    env.reset(seed_with_goal(goal));
    const auto r = run(env, kViaButton[goal]);
    EXPECT_EQ(r.steps, 9);
    EXPECT_DOUBLE_EQ(r.ret, 82.0);
    EXPECT_TRUE(r.last.terminated);
    EXPECT_TRUE(r.last.success);
    EXPECT_TRUE(env.lit());
  }
}

TEST(TigerDoor, WallsBlock) {
  TigerDoor env;
  env.reset(0);
  for (float a : {kUp, kLeft, kRight}) {  // the start cell is open only downwards
    const auto r = env.step({a});
    EXPECT_EQ(env.agent(), TigerDoor::kStart);
    EXPECT_EQ(r.reward, -2.0);
    EXPECT_FALSE(r.terminated);
  }
  EXPECT_EQ(env.steps(), 3);
  run(env, {kDown, kDown, kDown, kDown});  // (1,4) is the bottom of the left corridor
  EXPECT_EQ(env.agent(), (GridCell{1, 4}));
  run(env, {kRight, kLeft});
  EXPECT_EQ(env.agent(), (GridCell{1, 4})) << "(2,4) is a wall; (0,4) is the outer wall";
}

TEST(TigerDoor, StaticMapHelpers) {
  EXPECT_TRUE(TigerDoor::is_wall({0, 0}));
  EXPECT_TRUE(TigerDoor::is_wall({-1, 3}));
  EXPECT_TRUE(TigerDoor::is_wall({7, 3}));
  EXPECT_FALSE(TigerDoor::is_wall(TigerDoor::kStart));
  EXPECT_FALSE(TigerDoor::is_wall(TigerDoor::kButton));
  EXPECT_FALSE(TigerDoor::is_wall(TigerDoor::kDoors[0]));
  EXPECT_FALSE(TigerDoor::is_wall(TigerDoor::kDoors[1]));
  EXPECT_EQ(TigerDoor::cell_index({1, 1}), 0);
  EXPECT_EQ(TigerDoor::cell_index({5, 5}), 24);
  EXPECT_EQ(TigerDoor::cell_index({5, 2}), 9);
  int open = 0;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) open += !TigerDoor::is_wall({x, y});
  EXPECT_EQ(open, 12);
}

TEST(TigerDoor, TimeLimitTruncation) {
  auto env = env_from("{name: tiger_door, max_steps: 10}");
  ASSERT_EQ(env->max_steps(), 10);
  env->reset(1);
  for (int i = 1; i <= 10; ++i) {
    const auto r = env->step({kUp});  // into the wall
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, i == 10) << "step " << i;
    EXPECT_FALSE(r.success);
  }
  EXPECT_THROW(env->step({kUp}), std::logic_error);
  env->reset(1);  // a new episode starts over
  EXPECT_NO_THROW(env->step({kUp}));

  TigerDoor def;  // default limit 100
  def.reset(2);
  for (int i = 1; i < 100; ++i) ASSERT_FALSE(def.step({kLeft}).truncated);
  EXPECT_TRUE(def.step({kLeft}).truncated);
}

TEST(TigerDoor, TerminationBeatsTruncationOnTheLastStep) {
  auto env = env_from("{name: tiger_door, max_steps: 7}");
  auto* door = dynamic_cast<TigerDoor*>(env.get());
  ASSERT_NE(door, nullptr);
  door->reset(seed_with_goal(0));
  const auto r = run(*door, kToDoor[0]);
  EXPECT_TRUE(r.last.terminated);
  EXPECT_FALSE(r.last.truncated);
  EXPECT_TRUE(r.last.success);
}

TEST(TigerDoor, InvalidActionsThrow) {
  TigerDoor env;
  EXPECT_THROW(env.step({kDown}), std::logic_error) << "step() before reset()";
  env.reset(5);
  env.step({kDown});
  const GridCell before = env.agent();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<Vec> bad = {{}, {1.0f, 2.0f}, {nan}, {inf}, {-inf}, {1.5f}, {-1.0f}, {4.0f}, {0.999f}};
  for (const auto& a : bad) {
    EXPECT_THROW(env.step(a), tgrl::InvalidInput);
    EXPECT_EQ(env.agent(), before);
    EXPECT_EQ(env.steps(), 1);
    EXPECT_FALSE(env.done());
  }
  env.step({kDown});
  EXPECT_EQ(env.agent(), (GridCell{1, 3}));
  EXPECT_EQ(env.steps(), 2);
}

// ---------------------------------------------------------------------------------------------
// Observations

TEST(TigerDoor, TeacherObservation) {
  TigerDoor env;
  const auto obs = env.reset(seed_with_goal(1));
  const Vec& t = obs.teacher;
  ASSERT_EQ(t.size(), 30u);
  EXPECT_EQ(t[TigerDoor::cell_index(TigerDoor::kStart)], 1.0f);
  EXPECT_EQ(std::accumulate(t.begin(), t.begin() + 25, 0.0f), 1.0f);
  EXPECT_EQ(t[25], 0.0f);  // goal one-hot: door 1
  EXPECT_EQ(t[26], 1.0f);
  EXPECT_EQ(t[27], 1.0f);  // trap one-hot: door 0
  EXPECT_EQ(t[28], 0.0f);
  EXPECT_EQ(t[29], 0.0f);  // not lit
  const auto r = env.step({kDown});
  EXPECT_EQ(r.obs.teacher[TigerDoor::cell_index({1, 2})], 1.0f);
  EXPECT_EQ(r.obs.teacher[TigerDoor::cell_index(TigerDoor::kStart)], 0.0f);
}

TEST(TigerDoor, ButtonRevealVector) {
  for (int goal = 0; goal < 2; ++goal) {
    TigerDoor env(vector_config());
    auto obs = env.reset(seed_with_goal(goal));
    auto check_hidden = [](const tgrl::Observation& o) {
      for (int i = 25; i < 30; ++i) EXPECT_EQ(o.student[i], 0.0f) << "index " << i;
      // Apart from goal/trap/lit, the student sees what the teacher sees.
      for (int i = 0; i < 25; ++i) EXPECT_EQ(o.student[i], o.teacher[i]);
    };
    check_hidden(obs);
    for (float a : {kDown, kDown}) check_hidden(env.step({a}).obs);
    EXPECT_FALSE(env.lit());

    obs = env.step({kDown}).obs;  // onto the button
    EXPECT_TRUE(env.lit());
    EXPECT_EQ(obs.student, obs.teacher);
    EXPECT_EQ(obs.student[29], 1.0f);
    EXPECT_EQ(obs.student[25 + goal], 1.0f);
    EXPECT_EQ(obs.student[27 + (1 - goal)], 1.0f);

    obs = env.step({kUp}).obs;  // leaving the button: it stays lit
    EXPECT_TRUE(env.lit());
    EXPECT_EQ(obs.student, obs.teacher);
  }
}

TEST(TigerDoor, ButtonRevealPixels) {
  for (int goal = 0; goal < 2; ++goal) {
    TigerDoor env(noiseless_pixels());
    auto obs = env.reset(seed_with_goal(goal));
    for (int d = 0; d < 2; ++d) expect_colour(tile_centre(obs.student, TigerDoor::kDoors[d]), 1, 1, 0, "unlit door");
    expect_colour(tile_centre(obs.student, TigerDoor::kStart), 1, 0, 0, "agent");
    expect_colour(tile_centre(obs.student, TigerDoor::kButton), 1, 0.4f, 0.7f, "button");
    expect_colour(tile_centre(obs.student, {0, 0}), 0.5f, 0.5f, 0.5f, "wall");
    expect_colour(tile_centre(obs.student, {3, 3}), 0, 0, 0, "floor");
    // Tile edges have the tile's colour too (no borders).
    expect_colour(pixel(obs.student, 5 * 6, 2 * 6), 1, 1, 0, "door tile corner");
    expect_colour(pixel(obs.student, 5 * 6 + 5, 2 * 6 + 5), 1, 1, 0, "door tile corner");

    obs = run(env, {kDown, kDown, kDown}).last.obs;  // onto the button
    ASSERT_TRUE(env.lit());
    expect_colour(tile_centre(obs.student, TigerDoor::kButton), 1, 0, 0, "agent over the button");
    expect_colour(tile_centre(obs.student, TigerDoor::kDoors[goal]), 0, 1, 0, "goal");
    expect_colour(tile_centre(obs.student, TigerDoor::kDoors[1 - goal]), 0, 0, 1, "trap");

    obs = env.step({kUp}).obs;
    expect_colour(tile_centre(obs.student, TigerDoor::kButton), 1, 0.4f, 0.7f, "button again");
    expect_colour(tile_centre(obs.student, TigerDoor::kDoors[goal]), 0, 1, 0, "goal stays");
    expect_colour(tile_centre(obs.student, TigerDoor::kDoors[1 - goal]), 0, 0, 1, "trap stays");
  }
}

TEST(TigerDoor, PixelNoise) {
  TigerDoor noisy;  // noise 0.05
  TigerDoor clean(noiseless_pixels());
  const Vec a = noisy.reset(9).student, b = clean.reset(9).student;
  ASSERT_EQ(a.size(), b.size());
  double sq = 0.0;
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_GE(a[i], 0.0f);
    EXPECT_LE(a[i], 1.0f);
    differ += a[i] != b[i];
    sq += (a[i] - b[i]) * (a[i] - b[i]);
  }
  EXPECT_GT(differ, static_cast<int>(a.size()) / 2);
  // On grey walls (no clipping) the noise std is 0.05; elsewhere clipping shrinks it.
  const double rms = std::sqrt(sq / a.size());
  EXPECT_GT(rms, 0.015);
  EXPECT_LT(rms, 0.05);
  // The noise is redrawn every step.
  TigerDoor other;
  other.reset(9);
  EXPECT_NE(other.step({kUp}).obs.student, a);
}

TEST(TigerDoor, DeterministicForSeed) {
  TigerDoor a, b;
  auto oa = a.reset(1234), ob = b.reset(1234);
  EXPECT_EQ(oa.student, ob.student);
  EXPECT_EQ(oa.teacher, ob.teacher);
  for (float act : kViaButton[0]) {
    const auto ra = a.step({act}), rb = b.step({act});
    EXPECT_EQ(ra.obs.student, rb.obs.student);
    EXPECT_EQ(ra.obs.teacher, rb.obs.teacher);
    EXPECT_EQ(ra.reward, rb.reward);
  }
  // Resetting the same env again replays the episode; another seed gives other noise.
  EXPECT_EQ(a.reset(1234).student, oa.student);
  EXPECT_NE(a.reset(1235).student, oa.student);
}

TEST(TigerDoor, GoalIsFiftyFifty) {
  TigerDoor env(vector_config());
  int door1 = 0;
  const int n = 2000;
  for (int s = 0; s < n; ++s) {
    env.reset(static_cast<uint64_t>(s));
    door1 += env.goal_index();
  }
  const double frac = static_cast<double>(door1) / n;
  EXPECT_GT(frac, 0.45);
  EXPECT_LT(frac, 0.55);
}

TEST(TigerDoor, RenderRgb) {
  TigerDoor env;
  env.reset(seed_with_goal(1));
  std::vector<uint8_t> rgb;
  int w = 0, h = 0;
  env.render_rgb(rgb, w, h);
  ASSERT_EQ(w, 42);
  ASSERT_EQ(h, 42);
  ASSERT_EQ(rgb.size(), 42u * 42 * 3);
  auto at = [&](GridCell c) {
    const size_t i = 3 * (static_cast<size_t>(c.y * 6 + 3) * 42 + c.x * 6 + 3);
    return std::array<int, 3>{rgb[i], rgb[i + 1], rgb[i + 2]};
  };
  EXPECT_EQ(at(TigerDoor::kStart), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(at(TigerDoor::kDoors[0]), (std::array<int, 3>{255, 255, 0}));
  EXPECT_EQ(at({0, 0}), (std::array<int, 3>{128, 128, 128}));
  EXPECT_EQ(at(TigerDoor::kButton), (std::array<int, 3>{255, 102, 179}));
  run(env, {kDown, kDown, kDown});
  env.render_rgb(rgb, w, h);
  EXPECT_EQ(at(TigerDoor::kDoors[1]), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(at(TigerDoor::kDoors[0]), (std::array<int, 3>{0, 0, 255}));
}

// ---------------------------------------------------------------------------------------------
// The oracle teacher

TEST(TigerDoorOracle, Optimal) {
  for (int goal = 0; goal < 2; ++goal) {
    TigerDoor env(vector_config());
    TigerDoorOracle teacher;
    const uint64_t seed = seed_with_goal(goal);
    auto obs = env.reset(seed);
    teacher.reset(seed);
    EXPECT_FALSE(teacher.wrong_door());
    tgrl::StepResult r;
    int steps = 0;
    do {
      const auto dist = teacher.act(obs.teacher);
      ASSERT_EQ(dist.probs.size(), 4u);
      EXPECT_NEAR(std::accumulate(dist.probs.begin(), dist.probs.end(), 0.0f), 1.0f, 1e-6);
      r = env.step({static_cast<float>(argmax(dist.probs))});
      obs = r.obs;
      ++steps;
      EXPECT_NE(env.agent(), TigerDoor::kButton) << "the oracle never detours to the button";
    } while (!r.terminated && !r.truncated && steps < 20);
    EXPECT_EQ(steps, 7);
    EXPECT_TRUE(r.success);
    EXPECT_FALSE(env.lit());
  }
}

TEST(TigerDoorOracle, OneHotOnTheMapAndUniformAtADoor) {
  TigerDoorOracle teacher;
  auto obs_at = [](GridCell agent, int goal) {
    Vec v(30, 0.0f);
    v[TigerDoor::cell_index(agent)] = 1.0f;
    v[25 + goal] = 1.0f;
    v[27 + (1 - goal)] = 1.0f;
    return v;
  };
  EXPECT_EQ(teacher.act(obs_at({3, 3}, 0)).probs, (Vec{1, 0, 0, 0}));  // up to door 0
  EXPECT_EQ(teacher.act(obs_at({3, 3}, 1)).probs, (Vec{0, 0, 1, 0}));  // down to door 1
  EXPECT_EQ(teacher.act(obs_at({1, 4}, 0)).probs, (Vec{1, 0, 0, 0}));  // from the button: up
  EXPECT_EQ(teacher.act(obs_at({4, 2}, 0)).probs, (Vec{0, 1, 0, 0}));
  EXPECT_EQ(teacher.act(obs_at({4, 2}, 1)).probs, (Vec{0, 0, 0, 1}));  // back around
  EXPECT_EQ(teacher.act(obs_at({5, 2}, 0)).probs, (Vec{0.25f, 0.25f, 0.25f, 0.25f}));
  EXPECT_EQ(teacher.act(obs_at({5, 4}, 0)).probs, (Vec{0.25f, 0.25f, 0.25f, 0.25f}));
}

TEST(TigerDoorOracle, RejectsMalformedObservations) {
  TigerDoorOracle teacher;
  Vec good(30, 0.0f);
  good[0] = 1.0f;
  good[25] = 1.0f;
  good[28] = 1.0f;
  EXPECT_NO_THROW(teacher.act(good));
  EXPECT_THROW(teacher.act(Vec(29, 0.0f)), tgrl::InvalidInput);
  Vec v = good;
  v[0] = 0.0f;  // no agent
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[1] = 1.0f;  // two agents; (2,1) is also a wall
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[0] = 0.0f;
  v[1] = 1.0f;  // agent inside a wall
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[25] = 0.0f;  // no goal
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
  v = good;
  v[29] = std::numeric_limits<float>::infinity();  // the lit flag
  EXPECT_THROW(teacher.act(v), tgrl::InvalidInput);
}

TEST(TigerDoorOracle, SuboptimalSuccessRate) {
  for (double p : {0.8, 0.4}) {
    auto env = env_from("{name: tiger_door, obs: vector}");
    YAML::Node tcfg = YAML::Load("{name: oracle}");
    tcfg["success_rate"] = p;
    auto teacher = tgrl::envs::make_teacher(*env, tgrl::ConfigReader(tcfg, "test", "teacher"));
    const int n = 2000;
    int successes = 0;
    for (int ep = 0; ep < n; ++ep) {
      const uint64_t seed = 1000 + static_cast<uint64_t>(ep);
      auto obs = env->reset(seed);
      teacher->reset(seed);
      tgrl::StepResult r;
      int steps = 0;
      do {
        r = env->step({static_cast<float>(argmax(teacher->act(obs.teacher).probs))});
        obs = r.obs;
        ++steps;
      } while (!r.terminated && !r.truncated);
      ASSERT_EQ(steps, 7) << "a committed teacher still takes a shortest path";
      ASSERT_TRUE(r.terminated);
      successes += r.success;
    }
    const double rate = static_cast<double>(successes) / n;
    EXPECT_NEAR(rate, p, 0.04) << "success_rate " << p;
  }
}

TEST(TigerDoorOracle, ExtremeSuccessRates) {
  TigerDoorOracle always(tgrl::envs::TigerDoorOracleConfig{1.0});
  TigerDoorOracle never(tgrl::envs::TigerDoorOracleConfig{0.0});
  for (uint64_t s = 0; s < 200; ++s) {
    always.reset(s);
    never.reset(s);
    EXPECT_FALSE(always.wrong_door());
    EXPECT_TRUE(never.wrong_door());
  }
  EXPECT_THROW(TigerDoorOracle(tgrl::envs::TigerDoorOracleConfig{1.5}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Registries and configuration

TEST(TigerDoorConfig, ReadThroughMakeEnv) {
  auto env = env_from("{name: tiger_door, obs: vector, noise: 0.0, max_steps: 42}");
  auto* door = dynamic_cast<TigerDoor*>(env.get());
  ASSERT_NE(door, nullptr);
  EXPECT_EQ(door->config().obs, TigerDoorConfig::Obs::Vector);
  EXPECT_EQ(door->config().noise, 0.0);
  EXPECT_EQ(door->max_steps(), 42);
  EXPECT_EQ(env_from("{name: tiger_door}")->student_obs_spec().shape, (std::vector<int64_t>{3, 42, 42}));
}

TEST(TigerDoorConfig, RefusesUnknownKeysAndBadValues) {
  EXPECT_THROW(env_from("{name: tiger_door, nosie: 0.1}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, obs: rgb}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, noise: 1.5}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, noise: -0.1}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, noise: loud}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, max_steps: 0}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, max_steps: 10001}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{name: tiger_door, max_steps: 2.5}"), tgrl::ConfigError);
  EXPECT_THROW(env_from("{}"), tgrl::ConfigError);
  try {
    env_from("{name: tigerdoor}");
    FAIL() << "an unknown name was accepted";
  } catch (const tgrl::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tigerdoor"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tiger_door"), std::string::npos) << "lists the known names: " << msg;
  }
  try {
    env_from("{name: tiger_door, nosie: 0.1}");
    FAIL();
  } catch (const tgrl::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("env.nosie"), std::string::npos) << e.what();
  }
}

TEST(TigerDoorConfig, TeacherFactory) {
  auto env = env_from("{name: tiger_door}");
  auto make = [&](const std::string& yaml) {
    return tgrl::envs::make_teacher(*env, tgrl::ConfigReader(YAML::Load(yaml), "test", "teacher"));
  };
  auto t = make("{}");  // name defaults to "oracle"
  auto* oracle = dynamic_cast<TigerDoorOracle*>(t.get());
  ASSERT_NE(oracle, nullptr);
  EXPECT_EQ(oracle->success_rate(), 1.0);
  EXPECT_EQ(dynamic_cast<TigerDoorOracle*>(make("{success_rate: 0.4}").get())->success_rate(), 0.4);
  EXPECT_THROW(make("{success_rate: 1.5}"), tgrl::ConfigError);
  EXPECT_THROW(make("{success_rate: 0.5, temperature: 1}"), tgrl::ConfigError);
  try {
    make("{name: expert}");
    FAIL();
  } catch (const tgrl::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("oracle"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(tgrl::envs::teacher_registry().contains("tiger_door/oracle"));
  EXPECT_TRUE(tgrl::envs::env_registry().contains("tiger_door"));
}

// ---------------------------------------------------------------------------------------------
// PNG output

TEST(Png, WritesSignature) {
  TigerDoor env;
  env.reset(0);
  std::vector<uint8_t> rgb;
  int w = 0, h = 0;
  env.render_rgb(rgb, w, h);
  const std::string path = ::testing::TempDir() + "tgrl_test_frame.png";
  tgrl::envs::write_png_rgb8(path, tgrl::envs::upscale_rgb8(rgb, w, h, 2), 2 * w, 2 * h);
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in.good());
  std::string head(8, '\0');
  in.read(&head[0], 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  in.seekg(0, std::ios::end);
  EXPECT_GT(in.tellg(), 100);
  std::remove(path.c_str());
}

TEST(Png, FailureNamesThePath) {
  const std::vector<uint8_t> rgb(3 * 4 * 4, 7);
  const std::string bad = "/nonexistent-dir-tgrl/frame.png";
  try {
    tgrl::envs::write_png_rgb8(bad, rgb, 4, 4);
    FAIL() << "writing into a missing directory succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(tgrl::envs::write_png_rgb8(::testing::TempDir() + "x.png", rgb, 5, 4), std::runtime_error);
}

TEST(Png, UpscaleNearest) {
  const std::vector<uint8_t> rgb = {1, 2, 3, 4, 5, 6};  // 2x1
  const auto up = tgrl::envs::upscale_rgb8(rgb, 2, 1, 2);  // 4x2
  const std::vector<uint8_t> row = {1, 2, 3, 1, 2, 3, 4, 5, 6, 4, 5, 6};
  std::vector<uint8_t> expect = row;
  expect.insert(expect.end(), row.begin(), row.end());
  EXPECT_EQ(up, expect);
  EXPECT_EQ(tgrl::envs::upscale_rgb8(rgb, 2, 1, 1), rgb);
  EXPECT_THROW(tgrl::envs::upscale_rgb8(rgb, 2, 1, 0), std::invalid_argument);
  EXPECT_THROW(tgrl::envs::upscale_rgb8(rgb, 3, 1, 2), std::invalid_argument);
}
