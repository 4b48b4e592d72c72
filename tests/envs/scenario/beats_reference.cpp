// Reading a BeATS reference run and putting lwrl's CTM day on its links (beats_reference.hpp).
#include "tests/envs/scenario/beats_reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "envs/ctm/ctm.hpp"

namespace lwrl::testing {
namespace {

constexpr double kMile_m = 1609.344;

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(fields(line));
  return rows;
}

// Adds, per interval, the values of the columns whose id `column_of_id` maps to a link index
// (the first file also gives the interval starts).
void add_vehicles(const std::string& path, const std::map<std::string, std::size_t>& column_of_id,
                  DayField& f, bool first) {
  const auto rows = read_csv(path);
  const auto& head = rows.at(0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (first) {
      f.interval_start_s.push_back(std::stod(rows[r][0]));
      f.veh.emplace_back();
    }
    std::vector<double>& v = f.veh.at(r - 1);
    for (std::size_t c = 3; c < head.size(); ++c) {
      auto it = column_of_id.find(head[c]);
      if (it == column_of_id.end()) continue;
      if (v.size() <= it->second) v.resize(it->second + 1, 0.0);
      v[it->second] += std::stod(rows[r][c]);
    }
  }
}

}  // namespace

Reference read_reference(const std::string& dir, const std::string& stem, bool with_hov) {
  Reference ref;
  const std::string base = dir + "/" + stem;
  std::map<int, std::pair<std::string, std::pair<double, double>>> by_order;
  for (const auto& row : read_csv(base + "_links.csv"))
    if (row.size() >= 7 && row[2] == "Freeway")
      by_order[std::stoi(row[5])] = {row[1], {std::stod(row[6]), std::stod(row[4])}};
  std::map<std::string, std::size_t> gp, hov;
  for (const auto& [order, link] : by_order) {
    gp[link.first] = ref.link_start_mi.size();
    // The HOV link -(2000 + n) runs beside Freeway link -n.
    if (!link.first.empty() && link.first[0] == '-')
      hov["-" + std::to_string(2000 + std::stoi(link.first.substr(1)))] = ref.link_start_mi.size();
    ref.link_start_mi.push_back(link.second.first);
    ref.link_length_mi.push_back(link.second.second);
  }
  add_vehicles(base + "_mainline_vehicles_5min.csv", gp, ref.beats, true);
  if (with_hov) add_vehicles(base + "_hov_vehicles_5min.csv", hov, ref.beats, false);
  for (auto& v : ref.beats.veh) v.resize(ref.link_start_mi.size(), 0.0);
  const std::string group = with_hov ? "mainline_plus_hov" : "mainline";
  for (const auto& row : read_csv(base + "_vht_vmt.csv"))
    if (row.size() >= 6 && row[0] == group) {
      ref.vht_veh_h = std::stod(row[4]);
      ref.vmt_veh_mi = std::stod(row[5]);
    }
  if (!(ref.vht_veh_h > 0)) throw std::runtime_error(base + "_vht_vmt.csv: no row " + group);
  return ref;
}

LwrlDay lwrl_day(const Scenario& s, const Reference& ref) {
  Ctm ctm(s);
  const std::size_t N = s.cells.size(), L = ref.link_start_mi.size();
  // Overlap of cell j with link k, as a fraction of the cell.
  std::vector<std::vector<std::pair<std::size_t, double>>> links_of(N);
  double x = 0;
  for (std::size_t j = 0; j < N; ++j) {
    const double a = x, b = x + s.cells[j].length_m;
    for (std::size_t k = 0; k < L; ++k) {
      const double la = ref.link_start_mi[k] * kMile_m, lb = la + ref.link_length_mi[k] * kMile_m;
      const double over = std::min(b, lb) - std::max(a, la);
      if (over > 0) links_of[j].push_back({k, over / s.cells[j].length_m});
    }
    x = b;
  }
  LwrlDay day;
  day.critical_veh.assign(L, 0.0);
  // An HOV cell counts on the links of the mainline cell beside it.
  std::vector<int> hov_of(N, -1);
  for (std::size_t h = 0; h < ctm.num_hov_cells(); ++h) hov_of[static_cast<std::size_t>(ctm.hov_beside(h))] = static_cast<int>(h);
  for (std::size_t j = 0; j < N; ++j)
    for (auto [k, w] : links_of[j]) {
      day.critical_veh[k] += ctm.critical_vehicles(j) * w;
      if (hov_of[j] >= 0) day.critical_veh[k] += ctm.critical_vehicles(N + static_cast<std::size_t>(hov_of[j])) * w;
    }
  const double from = 12 * 3600.0, to = 16 * 3600.0, dt = ctm.dt();
  const double interval = 300, first = ref.beats.interval_start_s.front();
  const double end = ref.beats.interval_start_s.back() + interval;
  double t = std::isfinite(s.day_start_s) ? s.day_start_s : 0.0;
  if (!s.initial_vehicles.empty())
    ctm.set_state(s.initial_vehicles, std::vector<double>(ctm.num_on_ramps(), 0.0),
                  s.hov_initial_vehicles());
  day.field.interval_start_s = ref.beats.interval_start_s;
  day.field.veh.assign(ref.beats.veh.size(), std::vector<double>(L, 0.0));
  std::vector<int> steps(ref.beats.veh.size(), 0);
  double vm_from = 0, vm_to = 0;
  for (; t < end - 1e-9; t += dt) {
    if (std::abs(t - from) < dt / 2) vm_from = ctm.totals().veh_m;
    if (std::abs(t - to) < dt / 2) vm_to = ctm.totals().veh_m;
    ctm.step(t, {});
    if (t >= from && t < to) {
      day.vht_veh_h += ctm.vehicles_on_cells() * dt / 3600;
      for (std::size_t r = 0; r < s.off_ramps.size(); ++r)
        day.off_veh[s.off_ramps[r].name] += ctm.off_ramp_flow_vph()[r] * dt / 3600;
      for (std::size_t r = 0; r < s.on_ramps.size(); ++r)
        day.on_veh[s.on_ramps[r].name] += ctm.on_ramp_flow_vph()[r] * dt / 3600;
    }
    if (t < first) continue;
    const auto i = static_cast<std::size_t>((t - first) / interval);
    if (i >= steps.size()) continue;
    ++steps[i];
    const auto n = ctm.vehicles();
    const auto hv = ctm.hov_vehicles();
    for (std::size_t j = 0; j < N; ++j)
      for (auto [k, w] : links_of[j])
        day.field.veh[i][k] += (n[j] + (hov_of[j] >= 0 ? hv[static_cast<std::size_t>(hov_of[j])] : 0.0)) * w;
  }
  for (std::size_t i = 0; i < steps.size(); ++i)
    for (double& v : day.field.veh[i]) v /= std::max(1, steps[i]);
  day.vmt_veh_mi = (vm_to - vm_from) / kMile_m;
  return day;
}

double congestion_start_s(const DayField& f, const std::vector<double>& critical_veh, double factor) {
  for (std::size_t i = 0; i < f.veh.size(); ++i)
    for (std::size_t k = 0; k < critical_veh.size(); ++k)
      if (f.veh[i][k] > factor * critical_veh[k]) return f.interval_start_s[i];
  return -1;
}

double field_vht(const DayField& f, double from_s, double to_s) {
  double v = 0;
  for (std::size_t i = 0; i < f.veh.size(); ++i)
    if (f.interval_start_s[i] >= from_s && f.interval_start_s[i] < to_s)
      for (double x : f.veh[i]) v += x * 300 / 3600;
  return v;
}

double relative_rms(const DayField& lwrl, const DayField& beats, const Reference& ref,
                    double from_s, double to_s) {
  double sq = 0, sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < beats.veh.size(); ++i) {
    if (beats.interval_start_s[i] < from_s || beats.interval_start_s[i] >= to_s) continue;
    for (std::size_t k = 0; k < ref.link_length_mi.size(); ++k) {
      const double b = beats.veh[i][k] / ref.link_length_mi[k];
      const double l = lwrl.veh[i][k] / ref.link_length_mi[k];
      sq += (l - b) * (l - b);
      sum += b;
      ++n;
    }
  }
  return n > 0 && sum > 0 ? std::sqrt(sq / n) / (sum / n) : 0.0;
}

}  // namespace lwrl::testing
