#include "tgrl_core/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tgrl {

namespace {
constexpr char kMagic[] = "TGRLCKPT1\n";
uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}
}  // namespace

void write_file_atomic(const std::string& path, const std::string& data) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot open for writing");
  size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error(path + ": write failed");
    }
    off += static_cast<size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": rename failed");
}

void write_checkpoint(const std::string& path, const Sections& sections) {
  std::ostringstream os;
  os << kMagic << sections.size() << '\n';
  for (auto& kv : sections) os << kv.first << '\n' << kv.second.size() << ' ' << fnv1a(kv.second) << '\n' << kv.second;
  write_file_atomic(path, os.str());
}

Sections read_checkpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open checkpoint");
  std::string magic(sizeof(kMagic) - 1, '\0');
  f.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (!f || magic != kMagic) throw std::runtime_error(path + ": not a tgrl checkpoint (bad header)");
  size_t n = 0;
  if (!(f >> n) || n > 1000) throw std::runtime_error(path + ": corrupt section count");
  f.get();
  Sections out;
  for (size_t i = 0; i < n; ++i) {
    std::string name;
    std::getline(f, name);
    uint64_t size = 0, sum = 0;
    if (!(f >> size >> sum)) throw std::runtime_error(path + ": corrupt header of section " + std::to_string(i));
    f.get();
    std::string data(size, '\0');
    f.read(data.data(), static_cast<std::streamsize>(size));
    if (!f) throw std::runtime_error(path + ": truncated section '" + name + "'");
    if (fnv1a(data) != sum) throw std::runtime_error(path + ": checksum mismatch in section '" + name + "'");
    out.emplace_back(name, std::move(data));
  }
  return out;
}

const std::string* find_section(const Sections& sections, const std::string& name) {
  for (const auto& kv : sections)
    if (kv.first == name) return &kv.second;
  return nullptr;
}

const std::string& get_section(const Sections& sections, const std::string& name, const std::string& path) {
  if (const std::string* s = find_section(sections, name)) return *s;
  throw std::runtime_error(path + ": checkpoint has no '" + name + "' section");
}

void write_counters(std::ostream& os, const TrainerCounters& c) {
  os << c.env_steps << ' ' << c.episodes << ' ' << c.iterations << ' ' << c.updates << ' ';
}

bool read_counters(std::istream& is, TrainerCounters& c) {
  return static_cast<bool>(is >> c.env_steps >> c.episodes >> c.iterations >> c.updates);
}

}  // namespace tgrl
