#include "tgrl_ros/hand_publisher.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include <geometry_msgs/PoseStamped.h>

#include "tgrl_core/types.hpp"
#include "tgrl_ros/convert.hpp"

namespace tgrl_ros {

namespace {
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw tgrl::ConfigError("cannot read the hand URDF '" + path + "' for robot_description");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

HandPublisher::HandPublisher(ros::NodeHandle nh, const tgrl::envs::HandPen& env, const std::string& world)
    : world_(world) {
  const std::string urdf = env.config().urdf.empty() ? tgrl::envs::default_hand_urdf_path() : env.config().urdf;
  nh.setParam("robot_description", read_file(urdf));
  forearm_body_ = mj_name2id(env.hand().model(), mjOBJ_BODY, "rh_forearm");
  if (forearm_body_ < 0) throw tgrl::ConfigError("hand model has no body rh_forearm (URDF '" + urdf + "')");
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  tactile_pub_ = nh.advertise<tgrl::TactileArray>("tactile", 10);
  pen_pub_ = nh.advertise<geometry_msgs::PoseStamped>("privileged/pen_pose", 10);
  goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("privileged/goal_pose", 10);
}

void HandPublisher::publish(const tgrl::envs::HandPen& env, const ros::Time& stamp) {
  const tgrl::envs::HandModel& hand = env.hand();
  const mjModel* m = hand.model();
  const mjData* d = env.data();
  std_msgs::Header h;
  h.stamp = stamp;
  if (joints_pub_.getNumSubscribers() > 0) {
    const auto& joints = hand.joints();
    std::vector<std::string> names;
    std::vector<double> pos, vel;
    for (const auto& j : joints) {
      names.push_back(j.name);
      pos.push_back(d->qpos[j.qpos_adr]);
      vel.push_back(d->qvel[j.dof_adr]);
    }
    joints_pub_.publish(to_joint_state(names, pos.data(), vel.data(), h));
  }
  h.frame_id = world_;
  if (tactile_pub_.getNumSubscribers() > 0 && !hand.touch_names().empty()) {
    const auto& names = hand.touch_names();
    std::vector<double> xyz;
    xyz.reserve(3 * names.size());
    // The touch sensors are consecutive in the model (HandModel::touch_adr() is the first's value).
    int first = -1;
    for (int s = 0; s < m->nsensor; ++s)
      if (m->sensor_adr[s] == hand.touch_adr()) first = s;
    for (size_t i = 0; i < names.size(); ++i) {
      const int site = m->sensor_objid[first + static_cast<int>(i)];
      for (int k = 0; k < 3; ++k) xyz.push_back(d->site_xpos[3 * site + k]);
    }
    tactile_pub_.publish(to_tactile(names, d->sensordata + hand.touch_adr(), xyz.data(), h));
  }
  const geometry_msgs::Pose pen = to_pose(d->qpos + hand.pen_qpos_adr(), d->qpos + hand.pen_qpos_adr() + 3);
  geometry_msgs::Pose goal = pen;
  if (hand.goal_mocap() >= 0)
    goal = to_pose(d->mocap_pos + 3 * hand.goal_mocap(), d->mocap_quat + 4 * hand.goal_mocap());
  const geometry_msgs::Pose forearm = to_pose(d->xpos + 3 * forearm_body_, d->xquat + 4 * forearm_body_);
  geometry_msgs::PoseStamped ps;
  ps.header = h;
  if (pen_pub_.getNumSubscribers() > 0) {
    ps.pose = pen;
    pen_pub_.publish(ps);
  }
  if (goal_pub_.getNumSubscribers() > 0) {
    ps.pose = goal;
    goal_pub_.publish(ps);
  }
  tf_.sendTransform({to_transform(pen, h, "pen"), to_transform(goal, h, "goal"), to_transform(forearm, h, "rh_forearm")});
}

}  // namespace tgrl_ros
