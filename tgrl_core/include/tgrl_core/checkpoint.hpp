// Checkpoint files: named byte sections in one file, written atomically (temp file, fsync,
// rename), with a checksum so a torn or corrupt file is refused with its path.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tgrl {

using Sections = std::vector<std::pair<std::string, std::string>>;
void write_checkpoint(const std::string& path, const Sections& sections);
Sections read_checkpoint(const std::string& path);
/// Writes `data` to `path` via a temporary file and rename (readers never see a partial file).
void write_file_atomic(const std::string& path, const std::string& data);

}  // namespace tgrl
