// The YAML form of a corridor read back (envs/scenario/README.md): read with lwrl::Config so
// that every error names file:line and key, then checked for physical sense (validate.hpp).
// Cross-checks that need the CTM's node layout (a lane choice's node has an HOV cell downstream,
// its on-ramp merges there) are left to the Ctm constructor, as for on-ramp exits.
#include "envs/scenario/yaml_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>

#include "core/config.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "envs/scenario/regrid.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Fundamental-diagram keys of a cell or link; absent keys take `d` (the `fd:` section).
Cell read_fd(const Config& c, const Cell& d) {
  Cell x = d;
  x.lanes = c.get<double>("lanes", d.lanes, positive());
  x.capacity_vph_per_lane = c.get<double>("capacity_vph_per_lane", d.capacity_vph_per_lane,
                                          positive());
  x.free_flow_speed_kph = c.get<double>("free_flow_speed_kph", d.free_flow_speed_kph, positive());
  x.congestion_speed_kph =
      c.get<double>("congestion_speed_kph", d.congestion_speed_kph, positive());
  x.jam_density_vpkm_per_lane =
      c.get<double>("jam_density_vpkm_per_lane", d.jam_density_vpkm_per_lane, non_negative());
  // A jam density without a wave speed of its own defines the wave speed; both given must agree.
  if (x.jam_density_vpkm_per_lane > 0 && x.jam_density() > x.critical_density()) {
    const double w = x.congestion_wave_kph();
    if (!c.has("congestion_speed_kph")) x.congestion_speed_kph = w;
    else if (std::abs(w - x.congestion_speed_kph) > kWaveSpeedTolerance * w)
      c.fail("congestion_speed_kph",
             "disagrees with jam_density_vpkm_per_lane: the jam density gives a wave speed C / "
             "(k_jam - C/vf) = " + std::to_string(w) + " km/h; give one of the two");
  }
  Range drop = between(0, 1);
  drop.hi_open = true;
  x.capacity_drop = c.get<double>("capacity_drop", d.capacity_drop, drop);
  return x;
}

// A profile section: {start_s, dt_s, values: [...]} or {start_s, dt_s, csv: f.csv, column: c}.
Profile read_profile_section(const Config& p, double lo, double hi, const std::string& base_dir);

Profile read_profile(const Config& parent, const std::string& key, double lo, double hi,
                     const std::string& base_dir) {
  return read_profile_section(parent.section(key), lo, hi, base_dir);
}

// A split-ratio profile (an off-ramp's `split`, an exit's, a lane choice's `to_hov`): ratios in
// [0, 1], -1 where unknown (solved at every step by the CTM, docs/ctm.md; NaN in the Scenario).
Profile read_split(const Config& parent, const std::string& base_dir,
                   const std::string& key = "split") {
  Profile p = read_profile(parent, key, -kInf, kInf, base_dir);
  const Config section = parent.section(key);
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    double& v = p.values[k];
    if (v == -1) {
      v = std::numeric_limits<double>::quiet_NaN();
    } else if (!(v >= 0 && v <= 1)) {
      std::ostringstream os;
      os << "value " << k << " is " << v << ": expected a split ratio in [0, 1], or -1 where unknown";
      section.fail(section.has("values") ? "values" : "csv", os.str());
    }
  }
  return p;
}

Profile read_profile_section(const Config& p, double lo, double hi, const std::string& base_dir) {
  Profile out;
  // Finite values only: an infinite demand (.inf) would fill the queues with infinity.
  auto finite = [](Range r) {
    r.hi_open = std::isinf(r.hi);
    return r;
  };
  out.start_s = p.get<double>("start_s", 0.0, finite(non_negative()));
  out.dt_s = p.get<double>("dt_s", 300.0, finite(positive()));
  const bool inline_values = p.has("values"), from_csv = p.has("csv");
  if (inline_values && from_csv) p.fail("csv", "give either values or csv, not both");
  if (!inline_values && !from_csv)
    p.fail("", "missing values (a list) or csv (a file name, with column)");
  if (inline_values) {
    out.values = p.require<std::vector<double>>("values", finite(between(lo, hi)));
    if (out.values.empty()) p.fail("values", "expected at least one value");
    return out;
  }
  const std::string file = p.require<std::string>("csv");
  const std::string column = p.require<std::string>("column");
  std::filesystem::path csv_path(file);
  if (csv_path.is_relative()) csv_path = std::filesystem::path(base_dir) / csv_path;
  const CsvTable t = read_csv(csv_path.string());
  if (t.column(column) < 0) {
    std::string have;
    for (const auto& h : t.header) have += (have.empty() ? "" : ", ") + h;
    p.fail("column", "no column \"" + column + "\" in " + csv_path.string() + " (columns: " +
                         have + ")");
  }
  out.values = t.column_values(column);
  if (out.values.empty()) p.fail("csv", csv_path.string() + " has no data rows");
  const std::string problem = profile_problem(out, lo, hi, "column \"" + column + "\"");
  if (!problem.empty()) p.fail("csv", csv_path.string() + ": " + problem);
  return out;
}

// A ramp's `cell:` or, in the links form, `link:` (upstream cell of the link for an on-ramp,
// downstream cell for an off-ramp).
int read_ramp_cell(const Config& r, int n_cells, const std::vector<int>& link_first,
                   const std::vector<int>& link_last, bool on_ramp) {
  const bool has_cell = r.has("cell"), has_link = r.has("link");
  if (has_cell && has_link) r.fail("link", "give either cell or link, not both");
  if (has_link) {
    if (link_first.empty()) r.fail("link", "link: needs the links form of the mainline");
    const int l = r.require<int>("link", between(0, static_cast<double>(link_first.size()) - 1));
    return on_ramp ? link_first[l] : link_last[l];
  }
  if (!has_cell) r.fail("cell", "missing required key (expected cell or link)");
  return r.require<int>("cell", between(0, n_cells - 1));
}

std::string joined(const std::vector<std::string>& names) {
  std::string t;
  for (const auto& x : names) t += (t.empty() ? "" : ", ") + x;
  return t;
}

// `vehicle_types`: distinct, non-empty names.
std::vector<std::string> read_vehicle_types(const Config& c) {
  const auto names = c.get<std::vector<std::string>>("vehicle_types", {});
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) c.fail("vehicle_types", "name " + std::to_string(i) + " is empty");
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == names[i])
        c.fail("vehicle_types", "\"" + names[i] + "\" is given twice (names " + std::to_string(j) +
                                    " and " + std::to_string(i) + "): expected distinct names");
  }
  return names;
}

// A demand list by vehicle type (`key`): absent, or one profile per name of vehicle_types.
std::vector<Profile> read_by_type(const Config& parent, const std::string& key,
                                  const std::vector<std::string>& types,
                                  const std::string& base_dir) {
  std::vector<Profile> out;
  if (!parent.has(key)) return out;
  const auto items = parent.list(key);
  if (items.size() != types.size())
    parent.fail(key, "has " + std::to_string(items.size()) +
                         " profiles, expected one per vehicle type (" +
                         (types.empty() ? std::string("vehicle_types names none")
                                        : std::to_string(types.size()) + " in vehicle_types: " +
                                              joined(types)) +
                         ")");
  for (const Config& p : items) out.push_back(read_profile_section(p, 0, kInf, base_dir));
  return out;
}

// A lane choice's `type`: a name of vehicle_types; may be left out with at most one type.
int read_type(const Config& l, const std::vector<std::string>& types) {
  if (!l.has("type")) {
    if (types.size() > 1)
      l.fail("type", "missing required key (expected a vehicle type: " + joined(types) + ")");
    return 0;
  }
  const std::string name = l.require<std::string>("type");
  for (std::size_t k = 0; k < types.size(); ++k)
    if (types[k] == name) return static_cast<int>(k);
  l.fail("type", "unknown vehicle type \"" + name + "\": expected " +
                     (types.empty() ? std::string("no type (vehicle_types names none)")
                                    : "one of vehicle_types (" + joined(types) + ")"));
}

// A lane choice's `input` after the on-ramps are sorted: general, hov or an on-ramp's name.
int resolve_input(const Config& l, const std::string& input, const std::vector<OnRamp>& ramps) {
  std::vector<int> named;
  std::vector<std::string> names;
  for (std::size_t j = 0; j < ramps.size(); ++j) {
    names.push_back(ramps[j].name);
    if (ramps[j].name == input) named.push_back(static_cast<int>(j));
  }
  const bool keyword = input == "general" || input == "hov";
  if (keyword && !named.empty())
    l.fail("input", "\"" + input + "\" is ambiguous: an on-ramp has that name too (rename it)");
  if (input == "general") return LaneChoice::kFromGeneral;
  if (input == "hov") return LaneChoice::kFromHov;
  if (named.size() > 1)
    l.fail("input", "\"" + input + "\" is ambiguous: " + std::to_string(named.size()) +
                        " on-ramps have that name");
  if (named.empty())
    l.fail("input", "unknown on-ramp \"" + input +
                        "\": expected general, hov or the name of an on-ramp" +
                        (names.empty() ? std::string(" (there are none)")
                                       : " (" + joined(names) + ")"));
  return named[0];
}

}  // namespace

Scenario load_scenario_yaml(const std::string& path) {
  const Config c = Config::load_file(path);
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  Scenario s;
  s.name = c.get<std::string>("name", std::filesystem::path(path).stem().string());
  s.sim_dt_s = c.get<double>("sim_dt_s", 4.0, positive());
  const Cell defaults = read_fd(c.optional_section("fd"), Cell{});

  // Mainline: explicit cells, or links re-gridded into cells of about cell_length_m.
  const bool has_cells = c.has("cells"), has_links = c.has("links");
  if (has_cells && has_links) c.fail("links", "give either cells or links, not both");
  if (!has_cells && !has_links) c.fail("cells", "missing mainline (give cells or links)");
  std::vector<int> link_first, link_last;
  if (has_cells) {
    for (const Config& cc : c.list("cells", true)) {
      Cell cell = read_fd(cc, defaults);
      cell.length_m = cc.require<double>("length_m", positive());
      const std::string problem = cell_problem(cell, s.sim_dt_s);
      if (!problem.empty()) cc.fail("", problem);
      s.cells.push_back(cell);
    }
  } else {
    const double target_m = c.get<double>("cell_length_m", 200.0, positive());
    for (const Config& lc : c.list("links", true)) {
      const Cell fd = read_fd(lc, defaults);
      const double length_m = lc.require<double>("length_m", positive());
      const int count = lc.get<int>("cells", 0, between(1, kMaxCells));
      const int need = count > 0 ? count : regrid_count(length_m, target_m);
      if (need > kMaxCells - static_cast<int>(s.cells.size()))
        lc.fail("", "the mainline would have more than " + std::to_string(kMaxCells) +
                        " cells (length_m / cell_length_m = " + std::to_string(length_m / target_m) +
                        " here): at most " + std::to_string(kMaxCells) +
                        " cells; check the units of length_m and cell_length_m");
      link_first.push_back(static_cast<int>(s.cells.size()));
      append_link_cells(fd, length_m, target_m, count, s.cells);
      link_last.push_back(static_cast<int>(s.cells.size()) - 1);
      const std::string problem = cell_problem(s.cells.back(), s.sim_dt_s);
      if (!problem.empty()) lc.fail("", problem);
    }
  }
  if (s.cells.empty()) c.fail(has_cells ? "cells" : "links", "expected at least one entry");
  const int n = static_cast<int>(s.cells.size());

  s.mainline_demand_vph = read_profile(c, "mainline_demand_vph", 0, kInf, base_dir);
  s.vehicle_types = read_vehicle_types(c);
  s.mainline_demand_by_type_vph =
      read_by_type(c, "mainline_demand_by_type_vph", s.vehicle_types, base_dir);
  if (c.has("day_start_s")) s.day_start_s = c.get<double>("day_start_s", 0.0, between(0, 7 * 86400.0));
  if (c.has("initial_vehicles")) {
    s.initial_vehicles = c.get<std::vector<double>>("initial_vehicles", {}, non_negative());
    if (s.initial_vehicles.size() != s.cells.size())
      c.fail("initial_vehicles", "has " + std::to_string(s.initial_vehicles.size()) +
                                     " values, expected one per cell (" +
                                     std::to_string(s.cells.size()) + ")");
  }

  const auto on = c.list("on_ramps");
  for (std::size_t i = 0; i < on.size(); ++i) {
    const Config& r = on[i];
    OnRamp o;
    o.name = r.get<std::string>("name", "on_ramp_" + std::to_string(i));
    o.cell = read_ramp_cell(r, n, link_first, link_last, true);
    o.metered = r.get<bool>("metered", true);
    o.capacity_vph = r.get<double>("capacity_vph", 1900.0, positive());
    o.lanes = r.get<double>("lanes", 1.0, positive());
    o.queue_limit_veh = r.get<double>("queue_limit_veh", kInf, positive());
    o.demand_vph = read_profile(r, "demand_vph", 0, kInf, base_dir);
    o.demand_by_type_vph = read_by_type(r, "demand_by_type_vph", s.vehicle_types, base_dir);
    if (r.has("exits"))
      for (const Config& e : r.list("exits")) {
        RampExit x;
        x.off_ramp = e.require<std::string>("off_ramp");
        x.split = read_split(e, base_dir);
        e.finish();
        o.exits.push_back(std::move(x));
      }
    s.on_ramps.push_back(std::move(o));
  }
  const auto off = c.list("off_ramps");
  for (std::size_t i = 0; i < off.size(); ++i) {
    const Config& r = off[i];
    OffRamp o;
    o.name = r.get<std::string>("name", "off_ramp_" + std::to_string(i));
    o.cell = read_ramp_cell(r, n, link_first, link_last, false);
    o.capacity_vph = r.get<double>("capacity_vph", kInf, positive());
    o.split = read_split(r, base_dir);
    s.off_ramps.push_back(std::move(o));
  }

  // HOV cells: a cell diagram like a mainline cell's (fd: defaults), the length of the cell beside.
  const auto hov = c.list("hov_cells");
  for (std::size_t h = 0; h < hov.size(); ++h) {
    const Config& hc = hov[h];
    HovCell x;
    x.beside = hc.require<int>("beside", between(0, n - 1));
    if (h > 0 && x.beside <= s.hov_cells.back().beside)
      hc.fail("beside", "is " + std::to_string(x.beside) + ", expected more than the previous HOV "
                        "cell's " + std::to_string(s.hov_cells.back().beside) +
                        " (HOV cells ordered by the cell they run beside, at most one per cell)");
    x.cell = read_fd(hc, defaults);
    x.cell.length_m = s.cells[static_cast<std::size_t>(x.beside)].length_m;
    const std::string problem = cell_problem(x.cell, s.sim_dt_s);
    if (!problem.empty()) hc.fail("", problem);
    x.initial_vehicles = hc.get<double>("initial_vehicles", 0.0, non_negative());
    s.hov_cells.push_back(x);
  }
  // Lane choices name their on-ramp; its index is known once the ramps are sorted.
  std::vector<std::pair<Config, std::string>> inputs;
  for (const Config& l : c.list("lane_choices")) {
    LaneChoice x;
    x.node = l.require<int>("node", between(0, n));
    inputs.emplace_back(l, l.require<std::string>("input"));
    x.type = read_type(l, s.vehicle_types);
    x.to_hov = read_split(l, base_dir, "to_hov");
    s.lane_choices.push_back(std::move(x));
  }
  c.finish();
  sort_ramps_by_cell(s);
  for (std::size_t q = 0; q < inputs.size(); ++q)
    s.lane_choices[q].input = resolve_input(inputs[q].first, inputs[q].second, s.on_ramps);
  return s;
}

}  // namespace lwrl
