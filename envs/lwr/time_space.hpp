#pragma once
// Optional time-space diagram recording inside an env (density per cell per decision), written
// at the end of each episode with core/episode.hpp's writer. Recording allocates; it is off
// unless a path is given.
#include <string>

#include "core/episode.hpp"

namespace lwrl::lwr {

class TimeSpaceRecorder {
 public:
  explicit TimeSpaceRecorder(std::string path = "") : path_(std::move(path)) {}
  bool enabled() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  void start(int horizon) {
    if (!enabled()) return;
    r_ = EpisodeResult{};
    r_.time_s.reserve(horizon);
    r_.densities.reserve(horizon);
  }
  void record(double t_s, span<const double> rho) {
    if (!enabled()) return;
    r_.time_s.push_back(t_s);
    r_.densities.emplace_back(rho.begin(), rho.end());
  }
  void finish() const {
    if (enabled()) write_time_space_csv(r_, path_);
  }

 private:
  std::string path_;
  EpisodeResult r_;
};

}  // namespace lwrl::lwr
