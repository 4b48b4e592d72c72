#pragma once
// Checkpoint files: named binary blobs (e.g. "policy" -> torch-serialised parameters,
// "state" -> YAML text) in one file with a magic header and a checksum, written to a temporary
// file, fsync'ed and renamed over the target: a reader never sees a half-written file.
#include <cstdint>
#include <map>
#include <string>

namespace lwrl {

// Writes `bytes` to `path` atomically (temp file in the same folder, fsync, rename, fsync dir).
void atomic_write(const std::string& path, const std::string& bytes);
std::string read_file(const std::string& path);

class Checkpoint {
 public:
  std::map<std::string, std::string> entries;
  bool has(const std::string& name) const { return entries.count(name) != 0; }
  // The blob `name`; a runtime_error naming the file when absent.
  const std::string& at(const std::string& name) const;

  std::string serialize() const;
  void save(const std::string& path) const { atomic_write(path, serialize()); }
  // Rejects a foreign file ("not an lwrl checkpoint"), a truncated or corrupted one.
  static Checkpoint parse(const std::string& bytes, const std::string& what);
  static Checkpoint load(const std::string& path);

 private:
  std::string source_;
};

uint64_t fnv1a64(const char* data, std::size_t n);

}  // namespace lwrl
