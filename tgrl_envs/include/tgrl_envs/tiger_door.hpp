// Tiger Door: a 7x7 grid world where the agent must choose between two doors, one the goal and
// one the trap. Only a button reveals which is which to the student; the teacher sees it always.
// See /work/shared/reference/environments.md ("Tiger Door") for the task as specified.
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

namespace tgrl::envs {

namespace grid {
struct TileImage;
}

/// Configuration of the `env:` section for name "tiger_door".
struct TigerDoorConfig {
  enum class Obs { Pixels, Vector };
  /// `obs`: the student's observation, "pixels" (3x42x42 CHW image) or "vector" (30 floats).
  Obs obs = Obs::Pixels;
  /// `noise`: std of the Gaussian pixel noise, in [0, 1] (pixels only; 0 disables it).
  double noise = 0.05;
  /// `max_steps`: time limit in steps, in [1, 10000]; the episode is truncated after it.
  int max_steps = 100;

  /// Reads the keys above from a section (does not call finish(); make_env does).
  static TigerDoorConfig from(ConfigReader& r);
};

/// A grid cell; x to the right, y down.
struct GridCell {
  int x = 0, y = 0;
  bool operator==(const GridCell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const GridCell& o) const { return !(*this == o); }
};

class TigerDoor : public Env {
 public:
  static constexpr int kSize = 7;      // grid width and height, walls included
  static constexpr int kInterior = 5;  // the interior (x, y in 1..5) indexed by cell_index()
  static constexpr int kTile = 6;      // pixels per cell side
  static constexpr int kPixels = kSize * kTile;  // 42
  static constexpr int kNumActions = 4;          // 0 up, 1 right, 2 down, 3 left
  /// Agent one-hot (25), goal one-hot (2), trap one-hot (2), lit flag (1).
  static constexpr int kObsSize = kInterior * kInterior + 2 + 2 + 1;  // 30
  static constexpr int kGoalOffset = 25, kTrapOffset = 27, kLitOffset = 29;

  static constexpr GridCell kStart{1, 1};
  static constexpr GridCell kButton{1, 4};
  /// The two candidate doors; "door index" 0 and 1 refer to this order everywhere.
  static constexpr std::array<GridCell, 2> kDoors{{{5, 2}, {5, 4}}};

  /// The map, one string per row y = 0..6: '#' wall, '.' floor, 'A' start, 'B' button, 'D' door.
  static const std::array<const char*, kSize>& layout();
  /// True outside the grid or on a '#' cell.
  static bool is_wall(GridCell c);
  /// Index of an interior cell in the agent one-hot: (y-1)*5 + (x-1).
  static int cell_index(GridCell c);
  /// The cell reached by `action` (0..3) from `c`; a move into a wall stays in place.
  static GridCell move(GridCell c, int action);

  /// Throws std::invalid_argument for out-of-range fields.
  explicit TigerDoor(TigerDoorConfig cfg = {});

  std::string name() const override { return "tiger_door"; }
  ObsSpec student_obs_spec() const override;
  ObsSpec teacher_obs_spec() const override { return {{kObsSize}}; }
  ActionSpec action_spec() const override;
  int max_steps() const override { return cfg_.max_steps; }
  Observation reset(uint64_t seed) override;
  /// Throws InvalidInput for a malformed action (state unchanged) and std::logic_error when
  /// called before reset() or after the episode ended.
  StepResult step(const Vec& action) override;
  std::vector<std::pair<std::string, double>> episode_info() const override {
    return {{"pressed_button", lit_ ? 1.0 : 0.0}};
  }

  /// A noiseless kPixels x kPixels RGB8 frame (row-major, 3 bytes per pixel) of the current
  /// state; goal and trap are coloured only once lit, like the student image.
  void render_rgb(std::vector<uint8_t>& rgb, int& width, int& height) const;

  const TigerDoorConfig& config() const { return cfg_; }
  GridCell agent() const { return agent_; }
  bool lit() const { return lit_; }
  int goal_index() const { return goal_; }
  int trap_index() const { return 1 - goal_; }
  int steps() const { return steps_; }
  /// True once the episode terminated or was truncated (step() then throws until reset()).
  bool done() const { return done_; }

 private:
  Vec teacher_obs() const;
  Vec student_obs();
  grid::TileImage picture() const;  // the noiseless kSize x kSize map, kTile pixels a cell
  Observation observe();

  TigerDoorConfig cfg_;
  std::mt19937_64 rng_;  // all randomness of the episode (door draw, pixel noise)
  GridCell agent_ = kStart;
  int goal_ = 0;
  bool lit_ = false;
  int steps_ = 0;
  bool started_ = false;
  bool done_ = false;
};

/// Configuration of the `teacher:` section for "tiger_door/oracle".
struct TigerDoorOracleConfig {
  /// `success_rate`: probability, drawn once per episode, of leading to the goal rather than the
  /// trap; in [0, 1].
  double success_rate = 1.0;
  static TigerDoorOracleConfig from(ConfigReader& r);
};

/// Shortest-path teacher on the privileged observation. Each action that starts a shortest path
/// to the target door (the other door counts as a wall) gets equal probability. The target is
/// the goal, except in episodes where the teacher committed to the wrong door (probability
/// 1 - success_rate, drawn in reset()). It never detours to the button.
class TigerDoorOracle : public Teacher {
 public:
  /// Throws std::invalid_argument unless success_rate is in [0, 1].
  explicit TigerDoorOracle(TigerDoorOracleConfig cfg = {});

  void reset(uint64_t seed) override;
  /// Throws InvalidInput unless `teacher_obs` is a well-formed 30-float Tiger Door observation.
  /// At a door (a terminal state) it returns the uniform distribution.
  ActionDist act(const Vec& teacher_obs) override;

  double success_rate() const { return cfg_.success_rate; }
  /// Whether this episode's draw sends the teacher to the trap.
  bool wrong_door() const { return wrong_door_; }

 private:
  TigerDoorOracleConfig cfg_;
  bool wrong_door_ = false;
  /// dist_[d][y][x]: number of moves from (x, y) to door d avoiding the other door; -1 if none.
  std::array<std::array<std::array<int, TigerDoor::kSize>, TigerDoor::kSize>, 2> dist_{};
};

}  // namespace tgrl::envs
