// Plain value types shared by environments, teachers and algorithms. No ROS, no torch.
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tgrl {

using Vec = std::vector<float>;

/// Index of the largest element; ties go to the lowest index (a discrete distribution's greedy action).
inline int64_t argmax(const Vec& v) {
  if (v.empty()) throw std::invalid_argument("argmax of an empty vector");
  return std::max_element(v.begin(), v.end()) - v.begin();
}

/// Shape of an observation: {D} for a vector, {C, H, W} for an image (row-major, CHW).
struct ObsSpec {
  std::vector<int64_t> shape;
  int64_t size() const {
    int64_t n = 1;
    for (auto s : shape) n *= s;
    return n;
  }
  bool is_image() const { return shape.size() == 3; }
  /// "[3, 15, 15]": the one spelling of a shape in error messages.
  static std::string shape_string(const std::vector<int64_t>& s) {
    std::string out = "[";
    for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
    return out + "]";
  }
  std::string shape_string() const { return shape_string(shape); }
};

/// Discrete(n): actions are one float holding the index 0..n-1. Box(n): n floats in [low, high].
struct ActionSpec {
  enum class Kind { Discrete, Box };
  Kind kind = Kind::Discrete;
  int64_t n = 0;
  Vec low, high;  // Box only
  bool discrete() const { return kind == Kind::Discrete; }
  /// Number of floats that store one action in the replay buffer.
  int64_t stored_size() const { return discrete() ? 1 : n; }
  /// Size of a teacher distribution: n probabilities, or n means followed by n stds.
  int64_t dist_size() const { return discrete() ? n : 2 * n; }
};

/// A teacher's action distribution: categorical probabilities, or a diagonal Gaussian.
struct ActionDist {
  Vec probs;      // Discrete: n probabilities summing to 1
  Vec mean, std;  // Box: n means, n standard deviations
  /// Flattened as stored in the replay buffer (ActionSpec::dist_size floats).
  Vec flat() const {
    if (!probs.empty()) return probs;
    Vec v(mean);
    v.insert(v.end(), std.begin(), std.end());
    return v;
  }
};

/// What the student and the teacher see at one time step.
struct Observation {
  Vec student;  // ObsSpec of Env::student_obs_spec()
  Vec teacher;  // privileged, Env::teacher_obs_spec()
};

struct StepResult {
  Observation obs;
  double reward = 0.0;
  bool terminated = false;  // a terminal state: no bootstrapping
  bool truncated = false;   // time limit: bootstrapping from obs
  bool success = false;
};

/// A goal-conditioned task's goal inside the learner's observation, for hindsight relabelling
/// (HER, `train.her_ratio`): where the goal's copies and the achieved goal sit (same size), and the
/// goal-dependent part of the step reward. A relabelled transition's reward is
/// r - reward(achieved', goal) + reward(achieved', new_goal), achieved' from the next observation,
/// so goal-independent terms (e.g. a drop penalty) are kept.
struct GoalSpace {
  std::vector<int64_t> goal_offsets;  // each copy of the goal in the observation
  int64_t achieved_offset = -1;       // the achieved goal (the state the goal is compared with)
  int64_t size = 0;                   // floats per goal
  std::function<double(const float* achieved, const float* goal)> reward;
  bool valid() const { return size > 0 && achieved_offset >= 0 && !goal_offsets.empty() && reward; }
};

/// Thrown for invalid actions, observations or messages (size, NaN, range).
struct InvalidInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown by an Env or Teacher that cannot finish the current episode (e.g. a remote simulator or
/// teacher label timed out). The Trainer drops the partial episode (it is never trained on) and
/// collects another one.
struct EpisodeAborted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tgrl
