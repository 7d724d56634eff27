// Memory (TGRL's "S11", after MiniGrid's MemoryS11): the agent must look at a cue object (a key
// or a ball) in the start room, then walk down a hallway to a split and step next to the object
// of the same kind. See /work/shared/reference/environments.md ("Memory").
//
// The map (x to the right, y down; rows 0-2 and 8-10 are solid wall):
//
//     x 0123456789A
//   y 3 #########o#   o (9,3): split object "top"     (key or ball, drawn per episode)
//     4 #c..#####t#   c (1,4): the cue (key or ball)  t (9,4): the cell next to the top object
//     5 #.........#   start (x, 5), x uniform in 1..8, facing east; hallway y = 5, x = 4..8
//     6 #...#####b#   b (9,6): the cell next to the bottom object
//     7 #########o#   o (9,7): split object "bottom"  (the other kind)
//
// Start room x 1..3, y 4..6 (cue in its top-left corner); a 1-wide hallway at y = 5 from the
// room's door (4,5) to (8,5); the vertical corridor x = 9, y 4..6 with the two objects at its
// ends. Objects are obstacles (a forward move into one keeps the pose). Stepping onto t or b ends
// the episode: the cell next to the object that matches the cue is success (+20 on that step),
// the other failure (-20); every other step costs -2. As in MiniGrid the split objects' order is
// drawn per episode too (independently of the cue), so the student must see both the cue and
// the split. MiniGrid's unreachable floor pockets are walls here. The 7x7 view is a plain square
// patch, not occluded by walls (MiniGrid's see_through_walls behaviour): the cue is visible
// exactly when it lies inside that square, e.g. from the hallway x <= 7 facing west.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tgrl_core/config.hpp"
#include "tgrl_core/env.hpp"
#include "tgrl_core/teacher.hpp"
#include "tgrl_core/types.hpp"
#include "tgrl_envs/gridworld.hpp"

namespace tgrl::envs {

/// Configuration of the `env:` section for name "memory".
struct MemoryConfig {
  enum class Obs { Pixels, Vector };
  /// `obs`: "pixels" (3x42x42 CHW image of the 7x7 view) or "vector" (7x7x4 one-hot, 196 floats).
  Obs obs = Obs::Pixels;
  /// `noise`: std of the Gaussian pixel noise, in [0, 1] (pixels only; 0 disables it).
  double noise = 0.05;
  /// `max_steps`: time limit in steps, in [1, 10000] (the paper: 121 = S^2).
  int max_steps = 121;
  static MemoryConfig from(ConfigReader& r);
};

class Memory : public Env {
 public:
  static constexpr int kSize = 11;
  static constexpr int kView = 7;
  static constexpr int kViewPixels = kView * grid::kTile;  // 42
  static constexpr int kNumActions = grid::kNumActions;     // 0 left, 1 right, 2 forward
  enum Object { kKey = 0, kBall = 1 };
  /// Cell types of the student's vector view, one-hot per view cell.
  enum CellType { kWall = 0, kFloor = 1, kKeyCell = 2, kBallCell = 3 };
  static constexpr int kCellTypes = 4;
  /// Student vector: index (row * 7 + col) * 4 + type, rows top (farthest) to bottom (agent row).
  static constexpr int kStudentVectorSize = kView * kView * kCellTypes;  // 196
  /// Teacher vector: agent x one-hot ([0,9): x-1), agent y one-hot ([9,18): y-1), heading
  /// one-hot ([18,22)), cue one-hot ([22,24): key, ball), top split object one-hot ([24,26)).
  static constexpr int kTeacherX = 0, kTeacherY = 9, kTeacherDir = 18, kTeacherCue = 22, kTeacherTop = 24;
  static constexpr int kTeacherObsSize = 26;

  static constexpr int kCueX = 1, kCueY = 4;
  static constexpr int kSplitX = 9, kTopObjectY = 3, kBottomObjectY = 7, kTopCellY = 4, kBottomCellY = 6;
  static constexpr int kStartY = 5;

  /// The map, one string per row y = 0..10: '#' wall, '.' floor, 'c' the cue, 'o' a split object.
  static const std::vector<std::string>& layout();
  /// True outside the grid or on a '#' of layout().
  static bool is_wall(int x, int y);

  explicit Memory(MemoryConfig cfg = {});

  std::string name() const override { return "memory"; }
  ObsSpec student_obs_spec() const override;
  ObsSpec teacher_obs_spec() const override { return {{kTeacherObsSize}}; }
  ActionSpec action_spec() const override;
  int max_steps() const override { return cfg_.max_steps; }
  /// Draws the cue, the split order and the start x from the seed.
  Observation reset(uint64_t seed) override;
  /// Throws InvalidInput for a malformed action (state unchanged) and std::logic_error when
  /// called before reset() or after the episode ended.
  StepResult step(const Vec& action) override;
  std::vector<std::pair<std::string, double>> episode_info() const override {
    return {{"saw_cue", saw_cue_ ? 1.0 : 0.0}};
  }

  /// Noiseless top-down RGB8 frame of the whole grid (66x66).
  void render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const;
  /// Noiseless RGB8 frame of the student's egocentric view (42x42).
  void render_view_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const;

  /// What the view shows at a world cell (kWall outside the grid).
  CellType cell_type(int x, int y) const;
  /// The y (4 or 6) of the success cell of this episode; the other is the failure cell.
  int success_y() const { return cue_ == top_ ? kTopCellY : kBottomCellY; }
  Object cue() const { return static_cast<Object>(cue_); }
  Object top_object() const { return static_cast<Object>(top_); }
  grid::Pose pose() const { return pose_; }
  int steps() const { return steps_; }
  bool done() const { return done_; }
  /// Whether the cue has been inside the student's view this episode.
  bool saw_cue() const { return saw_cue_; }
  const MemoryConfig& config() const { return cfg_; }

  /// Puts the agent at `p` (a free cell) without ending the episode; for tests and tools.
  /// Throws std::invalid_argument for a wall, object or terminal cell.
  void set_pose(const grid::Pose& p);

 private:
  bool cue_in_view() const;
  Vec teacher_obs() const;
  Vec student_obs();
  grid::TileImage view_image() const;

  MemoryConfig cfg_;
  std::mt19937_64 rng_;
  int cue_ = kKey, top_ = kKey;
  grid::Pose pose_{1, kStartY, 0};
  int steps_ = 0;
  bool started_ = false, done_ = false, saw_cue_ = false;
};

/// Configuration of the `teacher:` section for "memory/oracle".
struct MemoryOracleConfig {
  /// `success_rate`: probability, drawn once per episode, of leading to the correct cell rather
  /// than the other one; in [0, 1].
  double success_rate = 1.0;
  static MemoryOracleConfig from(ConfigReader& r);
};

/// Shortest-path teacher over (x, y, heading): a one-hot distribution on the first action of a
/// shortest path to the success cell (the failure cell and the objects count as walls; ties:
/// forward, left, right). It knows the cue, so it never visits the start room's cue. With
/// probability 1 - success_rate (drawn at reset) it commits to the failure cell instead. At a
/// terminal pose it returns the uniform distribution.
class MemoryOracle : public Teacher {
 public:
  explicit MemoryOracle(MemoryOracleConfig cfg = {});
  void reset(uint64_t seed) override;
  /// Throws InvalidInput unless `teacher_obs` is a well-formed 26-float observation.
  ActionDist act(const Vec& teacher_obs) override;
  bool wrong_cell() const { return wrong_; }
  double success_rate() const { return cfg_.success_rate; }

 private:
  MemoryOracleConfig cfg_;
  bool wrong_ = false;
  grid::HeadingPaths to_top_, to_bottom_;  // to (9,4) and to (9,6)
};

}  // namespace tgrl::envs
