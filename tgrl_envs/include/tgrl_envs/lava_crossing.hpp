// Lava Crossing (TGRL's "S15N10", after MiniGrid's LavaCrossing): a 15x15 grid with outer
// walls; the agent starts at (1,1) facing east and must reach the goal (13,13). Each episode
// `rivers` (10) lava rivers are drawn among the 12 candidates (columns and rows 2, 4, ..., 12);
// a river is a full line of lava across the interior with exactly one gap. Entering lava ends
// the episode. The student sees a 5x5 egocentric patch; the teacher sees the whole map.
// See /work/shared/reference/environments.md ("Lava Crossing").
//
// River generator (construction, no rejection sampling): the chosen vertical rivers split the
// interior into columns of rooms and the horizontal ones into rows of rooms. A monotone route of
// room moves (one east move per vertical river, one south move per horizontal river, in a
// random order) is drawn from the start room to the goal room, and each river gets its single
// gap where that route crosses it, at a random cell of the room side it crosses (never where two
// rivers meet). So a lava-free path from start to goal always exists; the tests check it by BFS.
#pragma once
#include <array>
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

/// Configuration of the `env:` section for name "lava_crossing".
struct LavaCrossingConfig {
  enum class Obs { Pixels, Vector };
  /// `obs`: "pixels" (3x30x30 CHW image of the 5x5 view) or "vector" (5x5x4 one-hot, 100 floats).
  Obs obs = Obs::Pixels;
  /// `noise`: std of the Gaussian pixel noise, in [0, 1] (pixels only; 0 disables it).
  double noise = 0.05;
  /// `max_steps`: time limit in steps, in [1, 10000] (the paper: 225 = S^2).
  int max_steps = 225;
  /// `rivers`: number of lava rivers, in [0, 12] (the paper: 10).
  int rivers = 10;
  static LavaCrossingConfig from(ConfigReader& r);
};

class LavaCrossing : public Env {
 public:
  static constexpr int kSize = 15;              // width and height, walls included
  static constexpr int kInterior = kSize - 2;   // 13
  static constexpr int kView = 5;               // egocentric view side
  static constexpr int kViewPixels = kView * grid::kTile;  // 30
  static constexpr int kNumActions = grid::kNumActions;     // 0 left, 1 right, 2 forward
  static constexpr int kMaxRivers = 12;
  /// Cell types of the student's vector view, one-hot per view cell.
  enum CellType { kWall = 0, kLava = 1, kGoal = 2, kFloor = 3 };
  static constexpr int kCellTypes = 4;
  /// Student vector: index (row * 5 + col) * 4 + type, rows top (farthest) to bottom (agent row).
  static constexpr int kStudentVectorSize = kView * kView * kCellTypes;  // 100
  /// Teacher vector: agent x one-hot ([0,13): x-1), agent y one-hot ([13,26): y-1), heading
  /// one-hot ([26,30): 0 east, 1 south, 2 west, 3 north), lava flag per interior cell
  /// ([30,199): index 30 + (y-1)*13 + (x-1)). Walls and the goal are fixed and not included.
  static constexpr int kTeacherX = 0, kTeacherY = 13, kTeacherDir = 26, kTeacherLava = 30;
  static constexpr int kTeacherObsSize = kTeacherLava + kInterior * kInterior;  // 199

  static constexpr grid::Pose kStart{1, 1, 0};
  static constexpr int kGoalX = 13, kGoalY = 13;

  /// A river: vertical (a column x = pos) or horizontal (a row y = pos), pos in {2, 4, ..., 12},
  /// with its gap at `gap` (the y of a vertical river's gap, the x of a horizontal one's).
  struct River {
    bool vertical = false;
    int pos = 0, gap = 0;
  };

  /// Throws std::invalid_argument for out-of-range fields.
  explicit LavaCrossing(LavaCrossingConfig cfg = {});

  std::string name() const override { return "lava_crossing"; }
  ObsSpec student_obs_spec() const override;
  ObsSpec teacher_obs_spec() const override { return {{kTeacherObsSize}}; }
  ActionSpec action_spec() const override;
  int max_steps() const override { return cfg_.max_steps; }
  /// Draws the rivers (a function of the seed only) and puts the agent at the start.
  Observation reset(uint64_t seed) override;
  /// Throws InvalidInput for a malformed action (state unchanged) and std::logic_error when
  /// called before reset() or after the episode ended.
  StepResult step(const Vec& action) override;
  std::vector<std::pair<std::string, double>> episode_info() const override {
    return {{"lava", in_lava_ ? 1.0 : 0.0}};
  }

  /// Noiseless top-down RGB8 frame of the whole grid (90x90), agent as a red triangle.
  void render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const;
  /// Noiseless RGB8 frame of the student's egocentric view (30x30).
  void render_view_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const;

  /// True outside the grid or on the outer wall.
  static bool is_wall(int x, int y);
  bool is_lava(int x, int y) const;
  /// What the student's view shows at a world cell (kWall outside the grid).
  CellType cell_type(int x, int y) const;
  const std::vector<River>& rivers() const { return rivers_; }
  grid::Pose pose() const { return pose_; }
  int steps() const { return steps_; }
  bool done() const { return done_; }
  const LavaCrossingConfig& config() const { return cfg_; }

 private:
  void draw_rivers();
  Vec teacher_obs() const;
  Vec student_obs();
  grid::TileImage view_image() const;

  LavaCrossingConfig cfg_;
  std::mt19937_64 rng_;  // the rivers, then pixel noise
  std::array<uint8_t, kSize * kSize> lava_{};
  std::vector<River> rivers_;
  grid::Pose pose_ = kStart;
  int steps_ = 0;
  bool started_ = false, done_ = false, in_lava_ = false;
};

/// Configuration of the `teacher:` section for "lava_crossing/oracle".
struct LavaCrossingOracleConfig {
  /// `success_rate`: probability, drawn once per episode, that the teacher leads to the goal;
  /// otherwise it walks into lava. In [0, 1].
  double success_rate = 1.0;
  /// `slip`: a second sub-optimal construction, per step instead of per episode. The label puts
  /// mass `slip` on the first action toward the nearest lava and 1 - slip on the goal action
  /// (the same action: 1). Acted out by sampling, it fails by stepping into lava now and then;
  /// its argmax stays the oracle's. In [0, 1); 0 (default): off. Combines with success_rate (an
  /// episode committed to lava ignores it).
  double slip = 0.0;
  /// `mistakes`: a third construction, systematic errors the student can see: for this fraction
  /// of the possible egocentric 5x5 views (chosen by a fixed hash of the view's cell types), the
  /// label is a one-hot on a fixed action (also from the hash) instead of the goal action. Every
  /// state that looks the same to the student gets the same label, so imitation copies the errors
  /// (loops, lava); reward can correct them. In [0, 1); 0 (default): off.
  double mistakes = 0.0;
  static LavaCrossingOracleConfig from(ConfigReader& r);
};

/// Shortest-path teacher over (x, y, heading) on the privileged map: a one-hot distribution on
/// the first action of a shortest lava-free path to the goal (ties: forward, left, right).
/// Sub-optimal version: at reset, with probability 1 - success_rate, it commits for the episode
/// to the nearest lava instead: the shortest path (same tie rule) to entering any lava cell. That
/// episode always fails (with at least one river there is always reachable lava; with none it
/// falls back to the goal). With `slip` > 0 each label is the mixture described there (no
/// randomness: a sampled teacher's success comes from sampling it, `tgrl_teacher_eval`).
/// With `mistakes` > 0 the hashed views get their fixed action as a one-hot (deterministic).
/// At a terminal pose (goal or lava) it returns the uniform distribution.
class LavaCrossingOracle : public Teacher {
 public:
  explicit LavaCrossingOracle(LavaCrossingOracleConfig cfg = {});
  void reset(uint64_t seed) override;
  /// Throws InvalidInput unless `teacher_obs` is a well-formed 199-float observation.
  ActionDist act(const Vec& teacher_obs) override;
  bool to_lava() const { return to_lava_; }
  double success_rate() const { return cfg_.success_rate; }

 private:
  LavaCrossingOracleConfig cfg_;
  bool to_lava_ = false;
  // Paths for the last map seen (rebuilt when the lava map changes).
  std::vector<uint8_t> map_;
  grid::HeadingPaths to_goal_, to_lava_paths_;
};

}  // namespace tgrl::envs
