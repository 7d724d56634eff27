// The one place where configuration is read and validated (YAML files, CLI key=value overrides
// and rosparams all end up here). Every component declares its fields through a ConfigReader;
// unknown keys, wrong types and out-of-range values raise ConfigError naming file, key and line.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tgrl {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Loads a YAML file; parse errors name the file, line and column.
YAML::Node load_yaml_file(const std::string& path);

/// A relative data file named in a config (shipped weights) is looked up from the working
/// directory, then from the source tree, so shipped files work from anywhere. Otherwise unchanged.
std::string resolve_data_path(const std::string& path);

/// Applies "a.b.c=value" overrides (the value is parsed as YAML). Creates missing keys, so a
/// misspelt key is then refused by the reader as unknown.
void apply_override(YAML::Node& root, const std::string& assignment);

class ConfigReader {
 public:
  /// `source` names the file (or "override", "rosparam") for error messages; `path` the key prefix.
  ConfigReader(YAML::Node node, std::string source, std::string path = "");

  double get_double(const std::string& key, double def,
                    double lo = -std::numeric_limits<double>::infinity(),
                    double hi = std::numeric_limits<double>::infinity());
  int64_t get_int(const std::string& key, int64_t def,
                  int64_t lo = std::numeric_limits<int64_t>::min(),
                  int64_t hi = std::numeric_limits<int64_t>::max());
  bool get_bool(const std::string& key, bool def);
  std::string get_string(const std::string& key, const std::string& def);
  /// A string restricted to `allowed`.
  std::string get_enum(const std::string& key, const std::string& def,
                       const std::vector<std::string>& allowed);
  std::vector<int64_t> get_int_list(const std::string& key, const std::vector<int64_t>& def,
                                    int64_t lo, int64_t hi);
  bool has(const std::string& key) const;
  /// A nested mapping (empty when absent). Its keys are checked by its own finish().
  ConfigReader child(const std::string& key);
  /// Throws ConfigError if the mapping holds keys that nobody read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string where(const std::string& key) const;

 private:
  YAML::Node lookup(const std::string& key);
  YAML::Node node_;
  std::string source_, path_;
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace tgrl
