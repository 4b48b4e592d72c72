#include "experiments/run_dir.hpp"

#include <filesystem>

namespace lwrl {

RunDir run_dir_for(const std::string& out, const std::string& name, uint64_t seed) {
  return {out.empty() ? "runs/" + name + "/" + std::to_string(seed) : out};
}

RunDir make_run_dir(const std::string& out, const std::string& name, uint64_t seed) {
  RunDir r = run_dir_for(out, name, seed);
  std::filesystem::create_directories(r.path);
  return r;
}

}  // namespace lwrl
