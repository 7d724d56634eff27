// hand_pen: reorient a pen in the Shadow Hand to a goal orientation, from touch and joint angles
// (the paper's Shadow Hand task; Gymnasium-Robotics HandManipulatePen with 92 touch sensors).
//
// Student observation (in this order; sizes for the defaults):
//   [0, 92)     touch: one value per touch sensor (see `touch`)
//   [92, 116)   24 joint positions (rad), Shadow's joint order (HandModel::joints())
//   [116, 140)  24 joint velocities (rad/s, clipped to +-10)            (velocities: true)
//   [140, 160)  the previous action (20, in [-1, 1])                   (prev_action: true)
//   [160, 164)  the goal orientation, quaternion wxyz                  (student_goal: true)
// The goal is a command (Gym's desired_goal, which the paper's HER agents also see), not state.
// Teacher observation: the student's, then the pen position as the offset from its start in
// units of 2 cm (3), pen quaternion wxyz (4), pen linear velocity in units of 0.1 m/s and angular
// velocity in rad/s (6, clipped to +-10), goal quaternion (4); with `axis_features`, then the pen's
// axis and the goal's axis in the world frame (3 + 3), their cross product (3) and dot product (1).
// Reward: -d, d = the angle between the pen's axis and the goal's axis (the rotation distance
// with the rotation about the pen's symmetry axis removed). Success: d < success_threshold at
// the last step (Gym's convention). A pen that falls off the palm ends the episode (terminated,
// `dropped` in episode_info) with a penalty (`drop_penalty`). Episodes last max_steps control steps of `substeps` x timestep.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tgrl_core/config.hpp"
#include "tgrl_core/env.hpp"
#include "tgrl_envs/hand_model.hpp"

namespace tgrl::envs {

struct HandPenConfig {
  std::string urdf;                 // `urdf`: path of the hand URDF ("" = default_hand_urdf_path())
  int max_steps = 100;              // `max_steps`: control steps per episode
  int substeps = 20;                // `substeps`: mj_step calls per control step (25 Hz at 0.002 s)
  double timestep = 0.002;          // `timestep`: s
  /// `goal_max_angle`: the goal is the initial orientation rotated by an angle drawn uniformly in
  /// [-goal_max_angle, goal_max_angle] about a uniformly random axis ("xyz" sampling). pi is the
  /// paper's task; smaller values are the difficulty knob for CPU budgets.
  double goal_max_angle = 3.14159265358979;
  double success_threshold = 0.1;   // `success_threshold`: rad
  enum class Touch { Raw, Log, Boolean } touch = Touch::Log;  // `touch`: raw (N) | log (log1p N) | boolean (> 0)
  bool relative_actions = false;    // `action_mode`: absolute | relative (center = current joint position)
  bool velocities = true;           // `velocities`: joint velocities in the student obs
  bool prev_action = true;          // `prev_action`: previous action in the student obs
  bool student_goal = true;         // `student_goal`: goal quaternion in the student obs
  double position_noise = 0.005;    // `position_noise`: uniform +- m on the pen's initial xy
  double drop_height = 0.05;        // `drop_height`: pen centre this far below its start = dropped
  /// `drop_penalty`: subtracted from the reward of the step that drops the pen. With reward -d,
  /// ending the episode early would otherwise save the agent its future negative rewards, so
  /// dropping would pay; 50 exceeds pi / (1 - 0.9) = 31.4, the worst discounted value of keeping
  /// the pen (gamma 0.9), so dropping never pays.
  double drop_penalty = 50.0;
  /// `observe`: student (touch + joints, the default) | privileged (the student observation is the
  /// teacher's: how the SAC teacher is trained, config/hand_pen/teacher.yaml).
  bool privileged = false;
  /// `axis_features`: append to the teacher observation what the reward is a function of, in a
  /// form without the quaternions' ambiguities: the pen's axis and the goal's axis as world unit
  /// vectors, their cross product (the rotation that aligns them, |.| = sin d) and their dot
  /// product (cos d). The quaternions already there also vary with the pen's spin about its own
  /// axis and with their sign, which the reward ignores. Off by default (the shipped teachers
  /// were trained without them; a teacher's observation size must match).
  bool axis_features = false;
  static HandPenConfig from(ConfigReader& r);
};

class HandPen : public Env {
 public:
  explicit HandPen(HandPenConfig cfg = {});
  ~HandPen() override;
  HandPen(const HandPen&) = delete;
  HandPen& operator=(const HandPen&) = delete;

  /// Values the teacher observation adds to the student's: pen position, quaternion, linear and
  /// angular velocity, goal quaternion.
  static constexpr int kPrivilegedSize = 3 + 4 + 6 + 4;
  /// Values `axis_features` adds after them.
  static constexpr int kAxisFeatureSize = 3 + 3 + 3 + 1;
  int privileged_size() const { return kPrivilegedSize + (cfg_.axis_features ? kAxisFeatureSize : 0); }

  std::string name() const override { return "hand_pen"; }
  ObsSpec student_obs_spec() const override {
    return {{cfg_.privileged ? student_size_ + privileged_size() : student_size_}};
  }
  ObsSpec teacher_obs_spec() const override { return {{student_size_ + privileged_size()}}; }
  ActionSpec action_spec() const override;
  int max_steps() const override { return cfg_.max_steps; }
  Observation reset(uint64_t seed) override;
  /// Throws InvalidInput (state unchanged) for a wrong size, a NaN, or a value outside [-1, 1];
  /// std::logic_error before reset() or after the episode ended.
  StepResult step(const Vec& action) override;
  std::vector<std::pair<std::string, double>> episode_info() const override;
  /// With `observe: privileged`: the goal quaternion (at the end, and in the student part when
  /// `student_goal`), the pen quaternion as the achieved goal, reward -axis_distance. The student
  /// observation holds no pen pose, so it has no goal space (invalid); neither has one with
  /// `axis_features`, whose goal-dependent values a relabelled goal quaternion would leave stale.
  GoalSpace goal_space() const override;

  /// The distance the reward uses (see the header comment), for quaternions wxyz of the pen body;
  /// `axis` is the pen's symmetry axis in its body frame.
  static double axis_distance(const std::array<double, 4>& q_a, const std::array<double, 4>& q_b,
                              const std::array<double, 3>& axis = {0, 0, 1});

  const HandModel& hand() const { return *hand_; }
  const mjData* data() const { return d_; }
  mjData* mutable_data() { return d_; }
  std::array<double, 4> pen_quat() const;
  std::array<double, 4> goal_quat() const { return goal_; }
  double distance() const { return axis_distance(pen_quat(), goal_, pen_axis_); }
  bool pen_on_palm() const;
  int steps() const { return steps_; }
  const HandPenConfig& config() const { return cfg_; }
  /// Physics only: applies an action (already validated) for `substeps` steps.
  void apply_and_simulate(const Vec& action);

 private:
  Vec student_obs() const;
  Observation observe() const;
  HandPenConfig cfg_;
  std::unique_ptr<HandModel> hand_;
  mjData* d_ = nullptr;
  int student_size_ = 0;
  std::mt19937_64 rng_;
  std::array<double, 4> goal_{1, 0, 0, 0};
  std::array<double, 3> pen_axis_{0, 0, 1};  // the capsule's axis in the pen body frame
  Vec prev_action_;
  double start_z_ = 0;
  int steps_ = 0;
  bool started_ = false, done_ = false, dropped_ = false;
  double final_distance_ = 0;
};

}  // namespace tgrl::envs
