#pragma once
// Accidents (paper section IV-A, "Accidents"): a Poisson process of events, each lowering the
// capacity of one cell by a severity s (capacity x (1 - s)) and its free-flow speed by
// speed_factor * s for a random duration. At most max_active accidents at once (fixed storage:
// advance() allocates nothing).
#include <array>

#include "core/config.hpp"
#include "core/rng.hpp"
#include "envs/lwr/godunov.hpp"

namespace lwrl::lwr {

struct AccidentConfig {
  bool enabled = false;
  double rate_per_h = 4;           // mean number of new accidents per simulated hour
  double duration_min_s = 120, duration_max_s = 600;
  double severity_min = 0.3, severity_max = 0.7;  // fraction of capacity lost
  double speed_factor = 0.5;       // vf x (1 - speed_factor s)
  int first_cell = 0, last_cell = -1;  // cells where accidents may happen (-1: last cell)
  static AccidentConfig read(const Config& c, const AccidentConfig& defaults);
  static AccidentConfig read(const Config& c);
};

class Accidents {
 public:
  static constexpr int kMaxActive = 8;
  explicit Accidents(AccidentConfig cfg = {}) : cfg_(cfg) {}
  const AccidentConfig& config() const { return cfg_; }
  void reset() { active_ = 0; }
  // Advances the process to t_s + dt_s: ends expired accidents and may start new ones. Returns
  // true when the set of active accidents changed.
  bool advance(double t_s, double dt_s, int cells, Rng& rng);
  // Writes base parameters with the active accidents applied into `g`, then g.params_changed().
  void apply(const CellParams& base, Godunov& g) const;
  int active() const { return active_; }

 private:
  struct Event { int cell; double end_s, capacity_factor, speed_factor; };
  AccidentConfig cfg_;
  std::array<Event, kMaxActive> events_{};
  int active_ = 0;
};

inline AccidentConfig AccidentConfig::read(const Config& c) { return read(c, AccidentConfig()); }

}  // namespace lwrl::lwr
