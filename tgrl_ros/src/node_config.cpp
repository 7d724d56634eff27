#include "tgrl_ros/node_config.hpp"

#include <algorithm>
#include <sstream>

#include <ros/console.h>

#include "tgrl_core/config.hpp"

namespace tgrl_ros {

std::vector<std::string> get_string_list(const ros::NodeHandle& pnh, const std::string& name) {
  std::vector<std::string> out;
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return out;
  auto add_words = [&](const std::string& s) {
    std::istringstream is(s);
    for (std::string w; is >> w;) out.push_back(w);
  };
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    add_words(static_cast<std::string>(v));
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < v.size(); ++i) {
      if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
        throw tgrl::ConfigError("rosparam " + pnh.resolveName(name) + "[" + std::to_string(i) + "]: expected a string");
      add_words(static_cast<std::string>(v[i]));
    }
  } else {
    throw tgrl::ConfigError("rosparam " + pnh.resolveName(name) + ": expected a string or a list of strings");
  }
  return out;
}

NodeConfig load_node_config(const ros::NodeHandle& pnh, bool env_name_suffices, const std::string& logger) {
  NodeConfig c;
  std::string path, env;
  pnh.param<std::string>("config", path, "");
  pnh.param<std::string>("env", env, "");
  if (!path.empty()) {
    c.root = tgrl::load_yaml_file(path);
    c.source = path;
  } else if (env_name_suffices && !env.empty()) {
    c.root = YAML::Node(YAML::NodeType::Map);
    c.source = "rosparam";
  } else {
    throw tgrl::ConfigError("rosparam " + pnh.resolveName("config") + ": missing (path of a run YAML" +
                            std::string(env_name_suffices ? ", or set ~env" : "") + ")");
  }
  if (!env.empty()) c.root["env"]["name"] = env;
  c.overrides = get_string_list(pnh, "overrides");
  for (const auto& o : c.overrides) tgrl::apply_override(c.root, o);
  int seed = -1;
  pnh.param("seed", seed, -1);
  if (seed >= 0) c.root["seed"] = seed;
  std::string ov;
  for (const auto& o : c.overrides) ov += " " + o;
  ROS_INFO_NAMED(logger, "config %s%s%s, overrides:%s, seed %s", c.source.c_str(), env.empty() ? "" : ", env ",
                 env.c_str(), ov.empty() ? " none" : ov.c_str(), seed >= 0 ? std::to_string(seed).c_str() : "(file)");
  return c;
}

uint32_t episode_queue_size(int max_steps) {
  const int64_t episode = static_cast<int64_t>(max_steps < 0 ? 0 : max_steps) + 1;
  return static_cast<uint32_t>(std::max<int64_t>(100, 2 * episode));
}

double get_poll_wait(const ros::NodeHandle& pnh, double def) {
  double v = def;
  pnh.param("poll_wait", v, def);
  if (!(v >= 0.0 && v <= 0.1))
    throw tgrl::ConfigError("rosparam " + pnh.resolveName("poll_wait") + ": " + std::to_string(v) + " outside [0, 0.1] s");
  return v;
}

}  // namespace tgrl_ros
