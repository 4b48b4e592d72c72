#pragma once
// Run directory (docs/architecture.md): runs/<experiment>/<seed>/ with config.yaml, progress.csv,
// checkpoint.pt, policy.pt, eval.csv and figures.
#include <cstdint>
#include <string>

namespace lwrl {

struct RunDir {
  std::string path;
  std::string config() const { return path + "/config.yaml"; }
  std::string progress() const { return path + "/progress.csv"; }
  std::string checkpoint() const { return path + "/checkpoint.pt"; }
  std::string policy() const { return path + "/policy.pt"; }
  std::string eval() const { return path + "/eval.csv"; }
  std::string log() const { return path + "/train.log"; }
  std::string file(const std::string& name) const { return path + "/" + name; }
};

// runs/<name>/<seed> unless `out` is given; run_dir_for names it, make_run_dir also creates it.
RunDir run_dir_for(const std::string& out, const std::string& name, uint64_t seed);
RunDir make_run_dir(const std::string& out, const std::string& name, uint64_t seed);

}  // namespace lwrl
