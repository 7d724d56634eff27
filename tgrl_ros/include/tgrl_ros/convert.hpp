// The one converter between tgrl core types and tgrl messages (grid_map's GridMapRosConverter
// pattern). Every from-message function validates sizes against the env's specs and finiteness,
// and throws tgrl::InvalidInput with a message naming the field; nodes turn that into a
// throttled warning and drop the message.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Header.h>

#include "tgrl/ActionDistribution.h"
#include "tgrl/Command.h"
#include "tgrl/EnvObservation.h"
#include "tgrl/EnvStepResult.h"
#include "tgrl/EnvTransition.h"
#include "tgrl/TactileArray.h"
#include "tgrl_core/types.hpp"
#include "tgrl_envs/hand_pen.hpp"

namespace tgrl_ros {

/// Where an observation sits in a sim node's stream.
struct StepIndex {
  uint64_t episode_seed = 0;
  uint32_t episode = 0;   // the sim's episode counter
  uint32_t step = 0;      // index within the episode
  uint64_t step_id = 0;   // unique per sim node
  bool done = false;      // the episode ended with this observation
};

/// A header stamped now (ROS time) with `frame_id`.
std_msgs::Header make_header(const std::string& frame_id = "");

// ---- core -> message (inputs are trusted: they come from an Env/Teacher/Actor) ----
tgrl::EnvObservation to_msg(const tgrl::Vec& data, const tgrl::ObsSpec& spec, const StepIndex& idx,
                            const std_msgs::Header& header);
tgrl::EnvStepResult to_msg(const tgrl::StepResult& r, const StepIndex& acted_on, const std_msgs::Header& header);
tgrl::ActionDistribution to_msg(const tgrl::ActionDist& d, uint64_t step_id, const std_msgs::Header& header);
tgrl::Command to_command(const tgrl::Vec& action, uint64_t step_id, const std_msgs::Header& header);

// ---- robot-side messages (the Shadow Hand's; plain arrays, so no env type leaks in) ----
/// names.size() values are read from `pos` and `vel` (vel may be null: no velocities).
sensor_msgs::JointState to_joint_state(const std::vector<std::string>& names, const double* pos,
                                       const double* vel, const std_msgs::Header& header);
/// names.size() values, and as many xyz triples from `xyz` (null: positions left empty).
tgrl::TactileArray to_tactile(const std::vector<std::string>& names, const double* values, const double* xyz,
                              const std_msgs::Header& header);
/// Position xyz and quaternion wxyz (MuJoCo's order; normalised here) -> ROS pose (xyzw).
geometry_msgs::Pose to_pose(const double* xyz, const double* quat_wxyz);
geometry_msgs::TransformStamped to_transform(const geometry_msgs::Pose& pose, const std_msgs::Header& header,
                                             const std::string& child_frame);

// ---- message -> core (validated; throw tgrl::InvalidInput) ----
/// Checks `shape` (if given) equals the spec, the size, and that every value is finite.
tgrl::Vec from_msg(const tgrl::EnvObservation& m, const tgrl::ObsSpec& spec);
StepIndex index_of(const tgrl::EnvObservation& m);
/// Discrete: probs of size n, each in [0, 1], summing to 1 (+-1e-3), mean/std empty.
/// Box: mean and std of size n, finite, std > 0, probs empty.
tgrl::ActionDist from_msg(const tgrl::ActionDistribution& m, const tgrl::ActionSpec& spec);
/// Discrete: one integer-valued float in [0, n). Box: n finite floats in [low, high].
tgrl::Vec from_msg(const tgrl::Command& m, const tgrl::ActionSpec& spec);
/// Reward, flags (obs left empty: it arrives as its own EnvObservation). Checks the reward is finite.
tgrl::StepResult from_msg(const tgrl::EnvStepResult& m);

/// The hand_pen student observation from the robot-side topics, in HandPen's layout for `cfg`
/// (touch per cfg.touch, joint positions, velocities clipped to +-10, `prev_action`, goal
/// quaternion wxyz): what a policy on the robot sees. `joints` is matched by name against
/// `joint_names` (any order); `tactile` must hold `n_touch` values. Throws InvalidInput for a
/// missing joint, a wrong size or a non-finite value.
tgrl::Vec hand_student_obs(const tgrl::TactileArray& tactile, const sensor_msgs::JointState& joints,
                           const geometry_msgs::Pose& goal, const tgrl::Vec& prev_action,
                           const tgrl::envs::HandPenConfig& cfg, const std::vector<std::string>& joint_names,
                           size_t n_touch);

/// Throws InvalidInput naming `what` unless all n values are finite.
void check_finite(const float* v, size_t n, const std::string& what);

}  // namespace tgrl_ros
