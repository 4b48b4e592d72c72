#include "experiments/run_dir.hpp"

#include <filesystem>

namespace lwrl {

RunDir make_run_dir(const std::string& out, const std::string& name, uint64_t seed) {
  RunDir r{out.empty() ? "runs/" + name + "/" + std::to_string(seed) : out};
  std::filesystem::create_directories(r.path);
  return r;
}

}  // namespace lwrl
