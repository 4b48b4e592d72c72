#include "envs/lwr/accidents.hpp"

#include <algorithm>
#include <cmath>

namespace lwrl::lwr {

AccidentConfig AccidentConfig::read(const Config& c, const AccidentConfig& d) {
  AccidentConfig a = d;
  a.enabled = c.get<bool>("enabled", d.enabled);
  a.rate_per_h = c.get<double>("rate_per_h", d.rate_per_h, non_negative());
  a.duration_min_s = c.get<double>("duration_min_s", d.duration_min_s, positive());
  a.duration_max_s = c.get<double>("duration_max_s", std::max(d.duration_max_s, a.duration_min_s),
                                   at_least(a.duration_min_s));
  a.severity_min = c.get<double>("severity_min", d.severity_min, probability());
  a.severity_max = c.get<double>("severity_max", std::max(d.severity_max, a.severity_min),
                                 between(a.severity_min, 1));
  if (a.severity_max >= 1) c.fail("severity_max", "expected a number below 1 (a closed road)");
  a.speed_factor = c.get<double>("speed_factor", d.speed_factor, probability());
  a.first_cell = c.get<int>("first_cell", d.first_cell, at_least(0));
  a.last_cell = c.get<int>("last_cell", d.last_cell, at_least(-1));
  return a;
}

bool Accidents::advance(double t_s, double dt_s, int cells, Rng& rng) {
  if (!cfg_.enabled) return false;
  bool changed = false;
  const double t_end = t_s + dt_s;
  for (int k = 0; k < active_;) {
    if (events_[k].end_s <= t_end) {
      events_[k] = events_[--active_];
      changed = true;
    } else {
      ++k;
    }
  }
  // P(a new accident in dt) = 1 - exp(-rate dt) (at most one per call: dt is a few seconds).
  const double p = 1.0 - std::exp(-cfg_.rate_per_h * dt_s / 3600.0);
  if (rng.uniform() < p && active_ < kMaxActive) {
    const int last = cfg_.last_cell < 0 ? cells - 1 : std::min(cfg_.last_cell, cells - 1);
    const int first = std::min(cfg_.first_cell, last);
    Event e;
    e.cell = first + static_cast<int>(rng.uniform() * (last - first + 1));
    e.cell = std::min(e.cell, last);
    e.end_s = t_end + rng.uniform(cfg_.duration_min_s, cfg_.duration_max_s);
    const double s = rng.uniform(cfg_.severity_min, cfg_.severity_max);
    e.capacity_factor = 1.0 - s;
    e.speed_factor = 1.0 - cfg_.speed_factor * s;
    events_[active_++] = e;
    changed = true;
  }
  return changed;
}

void Accidents::apply(const CellParams& base, Godunov& g) const {
  CellParams& p = g.params();
  std::copy(base.vf.begin(), base.vf.end(), p.vf.begin());
  std::copy(base.w.begin(), base.w.end(), p.w.begin());
  std::copy(base.rho_jam.begin(), base.rho_jam.end(), p.rho_jam.begin());
  std::copy(base.capacity.begin(), base.capacity.end(), p.capacity.begin());
  for (int k = 0; k < active_; ++k) {
    const Event& e = events_[k];
    // The capacity drop is relative to the cell's own maximum flow.
    const double qmax = g.cell_diagram(e.cell).capacity();
    p.capacity[e.cell] = std::min(p.capacity[e.cell], qmax) * e.capacity_factor;
    p.vf[e.cell] *= e.speed_factor;
  }
  g.params_changed();
}

}  // namespace lwrl::lwr
