#pragma once
// Shared by the fuzz targets: the loaders read files, so each input is written to a scratch
// folder of this process (relative paths in an input, e.g. a scenario's csv:, resolve there,
// next to a small valid profile.csv). An lwrl::InputError is the correct outcome for bad input;
// anything else that escapes (another exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace lwrl::fuzz {

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("lwrl_fuzz_" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(d);
    std::ofstream(d / "profile.csv") << "t,demand_vph,split\n0,1200,0.1\n300,1500,0.2\n";
    return d;
  }();
  return dir;
}

// Writes the input to <scratch>/<name> and returns the path.
inline std::string write_input(const uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `f`; an InputError is swallowed (expected), everything else propagates to libFuzzer.
template <class F> void expect_input_error_or_success(F&& f) {
  try {
    f();
  } catch (const lwrl::InputError&) {
  }
}

}  // namespace lwrl::fuzz
