#include "tgrl_core/config.hpp"

#include <filesystem>
#include <sstream>

namespace tgrl {

namespace {
std::string mark_str(const YAML::Node& n) {
  const auto m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1) + ")";
}
std::string scalar_or_kind(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

std::string resolve_data_path(const std::string& p) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute() || fs::exists(p)) return p;
#ifdef TGRL_SOURCE_DIR
  const fs::path in_tree = fs::path(TGRL_SOURCE_DIR) / p;
  if (fs::exists(in_tree)) return in_tree.string();
#endif
  return p;
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    YAML::Node n = YAML::LoadFile(path);
    if (n.IsNull()) return YAML::Node(YAML::NodeType::Map);
    if (!n.IsMap()) throw ConfigError(path + ": the top level must be a mapping of keys");
    return n;
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML parse error: " + e.msg);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("override '" + assignment + "': expected key=value, e.g. algo.alpha=3");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("override '" + assignment + "': cannot parse value: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw ConfigError("override '" + assignment + "': empty key component");
    parts.push_back(p);
  }
  // yaml-cpp nodes are handles; reset() re-points a handle (operator= would overwrite content).
  YAML::Node cur;
  cur.reset(root);
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const YAML::Node existing = cur[parts[i]];
    if (existing.IsDefined() && !existing.IsNull() && !existing.IsMap())
      throw ConfigError("override '" + assignment + "': '" + parts[i] + "' is not a mapping");
    if (!existing.IsDefined() || existing.IsNull()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[parts[i]];
    cur.reset(next);
  }
  cur[parts.back()] = value;
}

ConfigReader::ConfigReader(YAML::Node node, std::string source, std::string path)
    : node_(node), source_(std::move(source)), path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    throw ConfigError(source_ + ": '" + (path_.empty() ? "<top>" : path_) + "' must be a mapping" +
                      mark_str(node_));
}

std::string ConfigReader::where(const std::string& key) const {
  return source_ + ": key '" + (path_.empty() ? key : path_ + "." + key) + "'";
}

void ConfigReader::fail(const std::string& key, const std::string& what) const {
  YAML::Node n = (node_.IsMap() && node_[key]) ? node_[key] : YAML::Node();
  throw ConfigError(where(key) + ": " + what + (n.IsDefined() ? mark_str(n) : ""));
}

YAML::Node ConfigReader::lookup(const std::string& key) {
  used_->insert(key);
  if (!node_.IsMap()) return YAML::Node();
  YAML::Node n = node_[key];
  return n;
}

bool ConfigReader::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

double ConfigReader::get_double(const std::string& key, double def, double lo, double hi) {
  YAML::Node n = lookup(key);
  double v = def;
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) fail(key, "expected a number, got " + scalar_or_kind(n));
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got " + scalar_or_kind(n));
    }
  }
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "value " << v << " out of range [" << lo << ", " << hi << "]";
    fail(key, os.str());
  }
  return v;
}

int64_t ConfigReader::get_int(const std::string& key, int64_t def, int64_t lo, int64_t hi) {
  YAML::Node n = lookup(key);
  int64_t v = def;
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) fail(key, "expected an integer, got " + scalar_or_kind(n));
    try {
      v = n.as<int64_t>();
    } catch (const YAML::Exception&) {
      // Accept 1e4-style integers written as floats when they are integral.
      try {
        const double d = n.as<double>();
        if (d != static_cast<double>(static_cast<int64_t>(d))) throw std::runtime_error("");
        v = static_cast<int64_t>(d);
      } catch (...) {
        fail(key, "expected an integer, got " + scalar_or_kind(n));
      }
    }
  }
  if (v < lo || v > hi)
    fail(key, "value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  return v;
}

bool ConfigReader::get_bool(const std::string& key, bool def) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  if (!n.IsScalar()) fail(key, "expected true or false, got " + scalar_or_kind(n));
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got " + scalar_or_kind(n));
  }
}

std::string ConfigReader::get_string(const std::string& key, const std::string& def) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  if (!n.IsScalar()) fail(key, "expected a string, got " + scalar_or_kind(n));
  return n.Scalar();
}

std::string ConfigReader::get_enum(const std::string& key, const std::string& def,
                                   const std::vector<std::string>& allowed) {
  const std::string v = get_string(key, def);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + v + "' is not one of: " + list);
}

std::vector<int64_t> ConfigReader::get_int_list(const std::string& key,
                                                const std::vector<int64_t>& def, int64_t lo,
                                                int64_t hi) {
  YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  if (!n.IsSequence()) fail(key, "expected a list of integers, got " + scalar_or_kind(n));
  std::vector<int64_t> out;
  for (const auto& e : n) {
    int64_t v = 0;
    try {
      v = e.as<int64_t>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a list of integers, got element " + scalar_or_kind(e));
    }
    if (v < lo || v > hi)
      fail(key, "element " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    out.push_back(v);
  }
  return out;
}

ConfigReader ConfigReader::child(const std::string& key) {
  YAML::Node n = lookup(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) fail(key, "expected a mapping, got " + scalar_or_kind(n));
  return ConfigReader(n.IsDefined() ? n : YAML::Node(), source_, path_.empty() ? key : path_ + "." + key);
}

void ConfigReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_->count(k)) {
      throw ConfigError(where(k) + ": unknown key" + mark_str(kv.first));
    }
  }
}

}  // namespace tgrl
