// The environment and teacher registries: the one list of what tgrl_envs provides.
#pragma once
#include <memory>
#include <string>

#include "tgrl_core/config.hpp"
#include "tgrl_core/env.hpp"
#include "tgrl_core/registry.hpp"
#include "tgrl_core/teacher.hpp"

namespace tgrl::envs {

/// Factories read their own keys from the `env:` section (minus `name`).
using EnvRegistry = Registry<Env, ConfigReader&>;
/// Keyed "<env>/<teacher>", e.g. "tiger_door/oracle"; reads the `teacher:` section (minus `name`).
using TeacherRegistry = Registry<Teacher, const Env&, ConfigReader&>;

const EnvRegistry& env_registry();
const TeacherRegistry& teacher_registry();

/// Reads `name` from the section, builds the env, and checks that no unknown key is left.
std::unique_ptr<Env> make_env(ConfigReader section);
std::unique_ptr<Teacher> make_teacher(const Env& env, ConfigReader section);

}  // namespace tgrl::envs
