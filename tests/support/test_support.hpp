#pragma once
// Shared helpers of the test files.
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace lwrl::testing {

// The InputError message that `f` throws, or "(no error)".
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A scratch folder under the system temp dir, removed with everything in it on destruction.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("lwrl_" + name + "_" + std::to_string(static_cast<long>(::getpid())))) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace lwrl::testing
