// Checkpoint files: round trip, and a truncated, corrupted or foreign file is rejected.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/checkpoint.hpp"
#include "core/error.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  auto d = fs::temp_directory_path() / ("lwrl_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string message_of(const std::string& bytes) {
  try {
    Checkpoint::parse(bytes, "ckpt.bin");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Checkpoint, RoundTripThroughAFile) {
  Checkpoint c;
  c.entries["policy"] = std::string("\0\1\2binary", 9);
  c.entries["state"] = "iteration: 3\n";
  const auto path = (temp_dir() / "checkpoint.pt").string();
  c.save(path);
  auto d = Checkpoint::load(path);
  EXPECT_EQ(d.entries, c.entries);
  EXPECT_EQ(d.at("state"), "iteration: 3\n");
  EXPECT_THROW(d.at("missing"), InputError);
  // No temporary file is left behind.
  int files = 0;
  for (auto& e : fs::directory_iterator(temp_dir())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(temp_dir());
}

TEST(Checkpoint, TruncatedFileIsRejectedAtEveryLength) {
  Checkpoint c;
  c.entries["a"] = std::string(100, 'x');
  c.entries["b"] = "yy";
  const std::string bytes = c.serialize();
  for (std::size_t n = 8; n < bytes.size(); ++n) {
    const std::string m = message_of(bytes.substr(0, n));
    EXPECT_TRUE(m.find("truncated") != std::string::npos ||
                m.find("corrupted") != std::string::npos) << n << ": " << m;
  }
}

TEST(Checkpoint, ForeignAndCorruptedFilesAreRejected) {
  EXPECT_EQ(message_of("PK\3\4 a zip file"), "ckpt.bin: not an lwrl checkpoint (bad magic)");
  EXPECT_EQ(message_of(""), "ckpt.bin: not an lwrl checkpoint (bad magic)");
  Checkpoint c;
  c.entries["a"] = std::string(1000, 'h');  // the middle byte lies in the data
  std::string bytes = c.serialize();
  bytes[bytes.size() / 2] ^= 0x40;
  EXPECT_EQ(message_of(bytes), "ckpt.bin: checkpoint is corrupted (checksum mismatch)");
}

TEST(AtomicWrite, ReplacesExistingFile) {
  const auto path = (temp_dir() / "f.txt").string();
  atomic_write(path, "one");
  atomic_write(path, "two");
  EXPECT_EQ(read_file(path), "two");
  fs::remove_all(temp_dir());
}
