// The built-in scenario "i210e": an I-210 East-like corridor made procedurally (no data from any
// file). Recipe, every step deterministic (fixed lwrl::Rng seed, smooth formulas):
//
//  1. Mainline: 167 cells of 200 m (33.4 km). Lanes by segment (5 to 8, with lane drops), per
//     cell capacity 1950-2100 veh/h/lane (smoothed noise), free-flow speed 65 mph +- 2,
//     congestion wave speed 19 mph +- 1 (triangular diagram, jam density C/vf + C/w), and a
//     capacity drop of 8 % on every cell (docs/ctm.md: BeATS' capacity_drop).
//  2. Three recurrent bottlenecks (kBottlenecks): a merge cell of 1950 veh/h/lane followed by a
//     4-cell stretch of 1900 veh/h/lane (a grade / weaving section). Once the merge cell
//     congests it discharges 0.92 x 1950 = 1794 veh/h/lane, below the stretch's 1900: the
//     bottleneck loses throughput, so keeping it uncongested (metering) pays off.
//  3. 29 metered on-ramps (capacity 1900 veh/h, unbounded queues): one at each bottleneck merge,
//     26 at jittered even spacing elsewhere; 25 off-ramps 1-3 cells upstream of on-ramps
//     (interchanges), split ratios 4-9 % (8-11 % within 14 cells upstream of a bottleneck,
//     whose exiting traffic a mainline queue blocks), +-10 % smooth variation over the day.
//  4. Demand (5-minute piecewise-constant profiles from 11:00 to 20:00 for the mainline and
//     every on-ramp) = reference level x day shape s(t). The reference levels come from a sweep
//     from upstream of the steady flows at s = 1 (14:00): ordinary ramps top the flow up to
//     0.80-0.86 of the tightest capacity before the next bottleneck (0.90 within 16 cells of
//     one); the last ramp before a bottleneck makes the flow reaching the merge
//     kBottleneckUse x stretch capacity minus the merge ramp's kBottleneckRamp (1250 veh/h).
//     s(t) rises smoothly from 0.86 at 12:00 to 1 at 14:00 and 1.05 over 15:00-16:00, then
//     falls back (raised cosines). Each profile has a +-3 % smooth wiggle.
//  Result (tests/agents/controllers, demand_noise 0): without metering the merge at cell 56
//  congests from about 14:00 and its queue reaches the upstream end (11 km) by 15:00; cells
//  100 and 138 follow; ALINEA lowers the VHT of 12:00-16:00 by about 7 %.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "envs/scenario/builtin.hpp"

namespace lwrl {
namespace {

constexpr int kCells = 167;
constexpr double kMph = 1.609344;  // km/h per mph
constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kSeed = 210;

// Lanes by segment: {first cell, lanes}. Lane drops (8->7, 7->6, 6->5) sit where off-ramps
// have lowered the flow.
constexpr std::array<std::pair<int, int>, 6> kLanes{{{0, 5},
                                                    {25, 6},
                                                    {70, 7},
                                                    {84, 8},
                                                    {112, 7},
                                                    {122, 6}}};
// Bottleneck merge cells; the kBottleneckLength cells after each have 1900 veh/h/lane.
constexpr std::array<int, 3> kBottlenecks{{56, 100, 138}};
constexpr int kBottleneckLength = 4;
constexpr double kBottleneckUse = 0.99;   // merge demand / stretch capacity at s = 1
constexpr double kBottleneckRamp = 1250;  // reference demand of the ramp at a merge (veh/h)

// Smooth noise in [-1, 1]: sum of a few random sinusoids of the cell index.
struct Smooth {
  std::array<double, 3> amp, freq, phase;
  explicit Smooth(Rng& rng) {
    for (int k = 0; k < 3; ++k) {
      amp[k] = rng.uniform(0.5, 1.0) / (k + 1);
      freq[k] = rng.uniform(0.5, 1.5) * (k + 1) * 2 * kPi / kCells * 3;
      phase[k] = rng.uniform(0, 2 * kPi);
    }
  }
  double operator()(double x) const {
    double s = 0, norm = 0;
    for (int k = 0; k < 3; ++k) {
      s += amp[k] * std::sin(freq[k] * x + phase[k]);
      norm += amp[k];
    }
    return s / norm;
  }
};

// Raised-cosine ramp from 0 (t <= a) to 1 (t >= b).
double ramp01(double t, double a, double b) {
  if (t <= a) return 0;
  if (t >= b) return 1;
  return 0.5 - 0.5 * std::cos(kPi * (t - a) / (b - a));
}

// Day shape s(t), t in hours of the day.
double day_shape(double h) {
  return 0.74 + 0.12 * ramp01(h, 10.0, 12.0) + 0.14 * ramp01(h, 12.0, 14.0) +
         0.05 * ramp01(h, 14.0, 15.0) - 0.15 * ramp01(h, 16.0, 17.5) - 0.15 * ramp01(h, 17.5, 19.5);
}

bool is_bottleneck(int cell) {
  return std::find(kBottlenecks.begin(), kBottlenecks.end(), cell) != kBottlenecks.end();
}

}  // namespace

Scenario builtin_i210e() {
  Rng rng(kSeed);
  Scenario s;
  s.name = "i210e";
  s.sim_dt_s = 4.0;
  const Smooth cap_noise(rng), vf_noise(rng), w_noise(rng);
  s.cells.resize(kCells);
  for (int i = 0; i < kCells; ++i) {
    Cell& c = s.cells[i];
    c.length_m = 200.0;
    for (const auto& [first, lanes] : kLanes)
      if (i >= first) c.lanes = lanes;
    c.capacity_vph_per_lane = 2025.0 + 75.0 * cap_noise(i);
    c.free_flow_speed_kph = (65.0 + 2.0 * vf_noise(i)) * kMph;
    c.congestion_speed_kph = (19.0 + 1.0 * w_noise(i)) * kMph;
    c.capacity_drop = 0.08;
  }
  for (int b : kBottlenecks) {
    s.cells[b].capacity_vph_per_lane = 1950.0;
    for (int k = 1; k <= kBottleneckLength; ++k) s.cells[b + k].capacity_vph_per_lane = 1900.0;
  }

  // On-ramps: the bottleneck merges, and 26 more at evenly spaced (jittered) positions among
  // the cells 3..162 that are at least 4 cells away from a bottleneck merge.
  std::vector<int> on_cells(kBottlenecks.begin(), kBottlenecks.end());
  std::vector<int> free_cells;
  for (int c = 3; c <= 162; ++c) {
    bool near = false;
    for (int b : kBottlenecks) near = near || std::abs(b - c) < 4;
    if (!near) free_cells.push_back(c);
  }
  const int others = 29 - static_cast<int>(kBottlenecks.size());
  const double spacing = static_cast<double>(free_cells.size()) / others;
  for (int k = 0; k < others; ++k) {
    const double x = (k + 0.5 + rng.uniform(-0.25, 0.25)) * spacing;
    on_cells.push_back(free_cells[static_cast<std::size_t>(x)]);
  }
  std::sort(on_cells.begin(), on_cells.end());
  // Off-ramps: 1-3 cells upstream of 25 of the on-ramps (skip every 7th non-bottleneck one),
  // always before each bottleneck merge.
  std::vector<int> off_cells;
  int skipped = 0;
  for (std::size_t j = 0; j < on_cells.size() && off_cells.size() < 25; ++j) {
    if (!is_bottleneck(on_cells[j]) && skipped < 4 && j % 7 == 3) { ++skipped; continue; }
    const int c = on_cells[j] - 1 - static_cast<int>(rng.uniform(0, 3));
    if (c >= 1 && (off_cells.empty() || c > off_cells.back())) off_cells.push_back(c);
  }

  // Splits (constant profiles with a small wiggle over the day).
  const double start_s = 11.0 * 3600, dt_s = 300;
  const int steps = 9 * 12;  // 11:00 to 20:00
  auto wiggle = [&](double amp) {
    const double f = rng.uniform(0.5, 1.5), p = rng.uniform(0, 2 * kPi);
    return [=](int k) { return 1.0 + amp * std::sin(2 * kPi * f * k / steps + p); };
  };
  for (std::size_t j = 0; j < off_cells.size(); ++j) {
    OffRamp r;
    r.name = "off_" + std::to_string(j);
    r.cell = off_cells[j];
    bool before_bottleneck = false;
    for (int b : kBottlenecks) before_bottleneck = before_bottleneck || (b - r.cell > 0 && b - r.cell < 14);
    const double beta = before_bottleneck ? rng.uniform(0.08, 0.11) : rng.uniform(0.04, 0.09);
    const auto w = wiggle(0.1);
    r.split.start_s = start_s;
    r.split.dt_s = dt_s;
    for (int k = 0; k < steps; ++k) r.split.values.push_back(beta * w(k));
    s.off_ramps.push_back(r);
  }

  // Reference demand levels by an upstream sweep of the steady flows at s = 1: q is the flow
  // entering cell i. An ordinary ramp tops q up to u x the tightest capacity before the next
  // bottleneck (u in [0.80, 0.86], 0.90 within 16 cells of a bottleneck), except the last ramp before a bottleneck, which tops it up to
  // kBottleneckUse x the stretch capacity minus the merge ramp's kBottleneckRamp.
  const std::size_t R = on_cells.size();
  std::vector<double> ramp_ref(R), split_ref(kCells, 0.0);  // split ratio leaving cell i
  for (const OffRamp& r : s.off_ramps) split_ref[r.cell] += r.split.values[36];  // 14:00
  auto cap = [&](int i) { return s.cells[i].lanes * s.cells[i].capacity_vph_per_lane; };
  // Fraction of the flow entering cell a that is still on the mainline entering cell b >= a.
  auto kept = [&](int a, int b) {
    double f = 1;
    for (int i = a; i < b; ++i) f *= 1 - split_ref[i];
    return f;
  };
  const double mainline_ref = 0.78 * cap(0);
  double q = mainline_ref;
  for (std::size_t j = 0; j < R; ++j) {
    const int c = on_cells[j];
    q *= kept(j == 0 ? 0 : on_cells[j - 1], c);
    double d;
    if (is_bottleneck(c)) {
      d = kBottleneckRamp;
    } else if (j + 1 < R && is_bottleneck(on_cells[j + 1])) {
      const int b = on_cells[j + 1];
      const double target = kBottleneckUse * cap(b + 1) - kBottleneckRamp;  // entering b
      d = target / kept(c, b) - q;
    } else {
      int next = kCells;  // the next bottleneck merge (or the end)
      for (int b : kBottlenecks)
        if (b > c) next = std::min(next, b);
      double room = std::numeric_limits<double>::infinity();
      for (int i = c; i < next; ++i) room = std::min(room, cap(i) / kept(c, i));
      const double u = next - c < 16 && next < kCells ? 0.90 : rng.uniform(0.80, 0.86);
      d = u * room - q;
    }
    ramp_ref[j] = std::clamp(d, 150.0, 1700.0);
    q += ramp_ref[j];
  }
  auto profile = [&](double ref) {
    Profile p;
    p.start_s = start_s;
    p.dt_s = dt_s;
    const auto w = wiggle(0.03);
    for (int k = 0; k < steps; ++k) {
      const double h = (start_s + (k + 0.5) * dt_s) / 3600.0;
      p.values.push_back(ref * day_shape(h) * w(k));
    }
    return p;
  };
  s.mainline_demand_vph = profile(mainline_ref);
  for (std::size_t j = 0; j < on_cells.size(); ++j) {
    OnRamp r;
    r.name = "on_" + std::to_string(j);
    r.cell = on_cells[j];
    r.metered = true;
    r.capacity_vph = 1900.0;
    r.lanes = 1.0;
    r.demand_vph = profile(ramp_ref[j]);
    s.on_ramps.push_back(r);
  }
  return s;
}

}  // namespace lwrl
