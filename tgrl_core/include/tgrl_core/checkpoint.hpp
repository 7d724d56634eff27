// Checkpoint files: named byte sections in one file, written atomically (temp file, fsync,
// rename), with a checksum so a torn or corrupt file is refused with its path.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace tgrl {

using Sections = std::vector<std::pair<std::string, std::string>>;
void write_checkpoint(const std::string& path, const Sections& sections);
Sections read_checkpoint(const std::string& path);
/// Writes `data` to `path` via a temporary file and rename (readers never see a partial file).
void write_file_atomic(const std::string& path, const std::string& data);
/// The section named `name`, or nullptr.
const std::string* find_section(const Sections& sections, const std::string& name);
/// The section named `name`; throws "<path>: checkpoint has no '<name>' section" if it is missing.
const std::string& get_section(const Sections& sections, const std::string& name, const std::string& path);

/// The counters that open the "trainer" section, in the order they are written. The trainer reads
/// and writes them through these two functions, and `tgrl_checkpoint info` prints them.
struct TrainerCounters {
  int64_t env_steps = 0, episodes = 0, iterations = 0, updates = 0;
};
/// Writes the four counters, space-separated, with a trailing space.
void write_counters(std::ostream& os, const TrainerCounters& c);
/// Reads them back; false (and the stream's failbit) if the text does not hold four integers.
bool read_counters(std::istream& is, TrainerCounters& c);

}  // namespace tgrl
