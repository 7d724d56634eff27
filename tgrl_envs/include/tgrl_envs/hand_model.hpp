// The Shadow Hand pen scene for MuJoCo, generated from urdf/shadow_hand.urdf (read with urdfdom)
// plus what URDF cannot hold: position actuators (J1+J2 coupled by fixed tendons), the 92 touch
// sites and sensors, the pen (free joint), the goal (visual only), floor and options. The MJCF
// text is compiled from an mjVFS, so the URDF stays the one description shared with rviz.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace tgrl::envs {

struct HandModelConfig {
  std::string urdf_path;      // empty: default_hand_urdf_path()
  double timestep = 0.002;    // s
  bool touch_sensors = true;  // false drops the 92 touch sensors (benchmark)
};

/// $TGRL_URDF if set, else <source dir>/urdf/shadow_hand.urdf.
std::string default_hand_urdf_path();

/// Joint i of the hand, in Shadow's order: rh_WRJ2, rh_WRJ1, rh_FFJ4..rh_FFJ1, rh_MFJ4..1,
/// rh_RFJ4..1, rh_LFJ5..1, rh_THJ5..1 (24).
struct HandJoint {
  std::string name;
  double lower = 0, upper = 0;
  int qpos_adr = -1, dof_adr = -1;
};

struct HandActuator {
  std::string name;  // rh_A_WRJ2, ..., rh_A_FFJ0 (J1+J2), ... (20)
  double ctrl_lower = 0, ctrl_upper = 0;
};

/// An owning handle of the compiled model with the indices the task needs.
class HandModel {
 public:
  HandModel(const HandModel&) = delete;
  HandModel& operator=(const HandModel&) = delete;
  ~HandModel();
  const mjModel* model() const { return m_; }
  const std::string& mjcf() const { return mjcf_; }
  const std::vector<HandJoint>& joints() const { return joints_; }        // 24
  const std::vector<HandActuator>& actuators() const { return actuators_; }  // 20, mjModel order
  const std::vector<std::string>& touch_names() const { return touch_names_; }  // 92 (or 0)
  int touch_adr() const { return touch_adr_; }  // sensordata index of the first touch value
  int pen_body() const { return pen_body_; }
  int pen_qpos_adr() const { return pen_qpos_adr_; }  // 7: xyz, quaternion wxyz
  int pen_dof_adr() const { return pen_dof_adr_; }    // 6: linear, angular velocity
  int goal_mocap() const { return goal_mocap_; }      // mocap index of the goal pen (visual only)
  int palm_body() const { return palm_body_; }
  /// Pen start: on the palm, in world coordinates (xyz, quaternion wxyz).
  const std::vector<double>& pen_initial_pose() const { return pen_initial_pose_; }
  /// The neutral pose that zero action holds (every actuator at the middle of its ctrlrange)
  /// with the pen at pen_initial_pose(): qpos (nq) and ctrl (nu); the MJCF keyframe "home".
  const std::vector<double>& home_qpos() const { return home_qpos_; }
  const std::vector<double>& home_ctrl() const { return home_ctrl_; }

  /// Reads the URDF (errors name the file) and compiles the generated MJCF.
  static std::unique_ptr<HandModel> load(const HandModelConfig& cfg);

 private:
  HandModel() = default;
  mjModel* m_ = nullptr;
  std::string mjcf_;
  std::vector<HandJoint> joints_;
  std::vector<HandActuator> actuators_;
  std::vector<std::string> touch_names_;
  int touch_adr_ = -1, pen_body_ = -1, pen_qpos_adr_ = -1, pen_dof_adr_ = -1, goal_mocap_ = -1,
      palm_body_ = -1;
  std::vector<double> pen_initial_pose_;
  std::vector<double> home_qpos_, home_ctrl_;
};

/// The MJCF text for a URDF file (what HandModel::load compiles; `tgrl_hand_mjcf` dumps it).
std::string generate_hand_mjcf(const std::string& urdf_path, const HandModelConfig& cfg);

/// Compiles MJCF text through an mjVFS (no file on disk). The caller owns the model
/// (mj_deleteModel). MuJoCo's error message is thrown as std::runtime_error.
mjModel* compile_mjcf(const std::string& xml);

}  // namespace tgrl::envs
