// The one list of environments and teachers. Adding one is a factory line here.
#include "tgrl_envs/registry.hpp"

#include "tgrl_core/policy_teacher.hpp"

#include "tgrl_envs/hand_pen.hpp"
#include "tgrl_envs/lava_crossing.hpp"
#include "tgrl_envs/memory.hpp"
#include "tgrl_envs/tiger_door.hpp"

namespace tgrl::envs {

const EnvRegistry& env_registry() {
  static const EnvRegistry reg = [] {
    EnvRegistry r("environment");
    r.add("tiger_door", [](ConfigReader& c) {
      return std::make_unique<TigerDoor>(TigerDoorConfig::from(c));
    });
    r.add("hand_pen", [](ConfigReader& c) { return std::make_unique<HandPen>(HandPenConfig::from(c)); });
    r.add("lava_crossing", [](ConfigReader& c) {
      return std::make_unique<LavaCrossing>(LavaCrossingConfig::from(c));
    });
    r.add("memory", [](ConfigReader& c) { return std::make_unique<Memory>(MemoryConfig::from(c)); });
    return r;
  }();
  return reg;
}

const TeacherRegistry& teacher_registry() {
  static const TeacherRegistry reg = [] {
    TeacherRegistry r("teacher");
    r.add("tiger_door/oracle", [](const Env&, ConfigReader& c) {
      return std::make_unique<TigerDoorOracle>(TigerDoorOracleConfig::from(c));
    });
    r.add("lava_crossing/oracle", [](const Env&, ConfigReader& c) {
      return std::make_unique<LavaCrossingOracle>(LavaCrossingOracleConfig::from(c));
    });
    r.add("memory/oracle", [](const Env&, ConfigReader& c) {
      return std::make_unique<MemoryOracle>(MemoryOracleConfig::from(c));
    });
    // A SAC policy trained on the privileged observation (config/hand_pen/teacher.yaml).
    r.add("hand_pen/policy", [](const Env& env, ConfigReader& c) {
      const std::string path = c.get_string("path", "config/hand_pen/teacher_policy_v4.pt");
      PolicyTeacherOptions o;
      o.std_floor = c.get_double("std_floor", o.std_floor, 1e-6, 10.0);
      o.deterministic = c.get_bool("deterministic", o.deterministic);
      try {
        return load_policy_teacher(tgrl::resolve_data_path(path), env.teacher_obs_spec(), env.action_spec(), o);
      } catch (const std::exception& e) {
        c.fail("path", e.what());
      }
    });
    return r;
  }();
  return reg;
}

std::unique_ptr<Env> make_env(ConfigReader section) {
  const auto& reg = env_registry();
  const std::string name = section.get_string("name", "");
  if (name.empty()) section.fail("name", "missing; known environments: " + reg.names_joined());
  if (!reg.contains(name))
    section.fail("name", "unknown environment '" + name + "' (known: " + reg.names_joined() + ")");
  auto env = reg.make(name, section);
  section.finish();  // refuse keys the factory did not read
  return env;
}

std::unique_ptr<Teacher> make_teacher(const Env& env, ConfigReader section) {
  const auto& reg = teacher_registry();
  const std::string name = section.get_string("name", "oracle");
  if (name == "none") {  // no teacher (reward-only learners); build_run refuses it for the others
    section.finish();
    return nullptr;
  }
  const std::string key = env.name() + "/" + name;
  if (!reg.contains(key)) {
    // List only the teachers of this environment, without the "<env>/" prefix.
    const std::string prefix = env.name() + "/";
    std::string known;
    for (const auto& n : reg.names())
      if (n.compare(0, prefix.size(), prefix) == 0)
        known += (known.empty() ? "" : ", ") + n.substr(prefix.size());
    section.fail("name", "unknown teacher '" + name + "' for environment '" + env.name() +
                             "' (known: " + (known.empty() ? "none" : known) + ")");
  }
  auto teacher = reg.make(key, env, section);
  section.finish();
  return teacher;
}

}  // namespace tgrl::envs
