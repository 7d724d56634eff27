// One registry per kind (environments, teachers, algorithms): a name -> factory table filled by
// an explicit list (tgrl_envs/src/registry.cpp, tgrl_core/src/algorithms.cpp), no static-init magic.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tgrl {

template <class T, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(Args...)>;
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}
  Registry& add(const std::string& name, Factory f) {
    if (!table_.emplace(name, std::move(f)).second)
      throw std::logic_error(kind_ + " '" + name + "' registered twice");
    return *this;
  }
  bool contains(const std::string& name) const { return table_.count(name) != 0; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (auto& kv : table_) out.push_back(kv.first);
    return out;
  }
  std::string names_joined() const {
    std::string s;
    for (auto& kv : table_) s += (s.empty() ? "" : ", ") + kv.first;
    return s;
  }
  std::unique_ptr<T> make(const std::string& name, Args... args) const {
    auto it = table_.find(name);
    if (it == table_.end())
      throw std::invalid_argument("unknown " + kind_ + " '" + name + "' (known: " + names_joined() + ")");
    return it->second(std::forward<Args>(args)...);
  }

 private:
  std::string kind_;
  std::map<std::string, Factory> table_;
};

}  // namespace tgrl
