// The environment interface. Implementations live in tgrl_envs; the ROS sim node wraps any of them.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tgrl_core/types.hpp"

namespace tgrl {

class Env {
 public:
  virtual ~Env() = default;
  virtual std::string name() const = 0;
  virtual ObsSpec student_obs_spec() const = 0;
  virtual ObsSpec teacher_obs_spec() const = 0;
  virtual ActionSpec action_spec() const = 0;
  virtual int max_steps() const = 0;
  /// Starts an episode; all randomness of the episode derives from `seed`.
  virtual Observation reset(uint64_t seed) = 0;
  /// Advances one control step. Throws InvalidInput for a malformed action (wrong size, NaN,
  /// out of range) without changing the state.
  virtual StepResult step(const Vec& action) = 0;
  /// Task-specific facts about the episode so far (e.g. "pressed_button"), averaged by evaluation.
  virtual std::vector<std::pair<std::string, double>> episode_info() const { return {}; }
  /// Goal-conditioned tasks whose student observation holds the goal and the achieved goal
  /// (for hindsight relabelling); an invalid (empty) GoalSpace otherwise.
  virtual GoalSpace goal_space() const { return {}; }
};

}  // namespace tgrl
