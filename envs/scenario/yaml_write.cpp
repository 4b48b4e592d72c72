// The YAML form of a corridor written (envs/scenario/README.md): what load_scenario_yaml
// (yaml_load.cpp) reads back to the same Scenario, written atomically.
#include "envs/scenario/yaml_io.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl {

namespace {

// Shortest text that reads back to the same double (std::to_chars round trip).
std::string exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

// NaN (an unknown split ratio) is written as -1.
std::string profile_text(const Profile& p) {
  std::string t = "{start_s: " + exact(p.start_s) + ", dt_s: " + exact(p.dt_s) + ", values: [";
  for (std::size_t k = 0; k < p.values.size(); ++k)
    t += (k ? ", " : "") + (std::isnan(p.values[k]) ? std::string("-1") : exact(p.values[k]));
  return t + "]}";
}

// The fundamental-diagram keys of a cell (no length), jam density and drop only when set.
std::string fd_text(const Cell& c) {
  std::string t = "lanes: " + exact(c.lanes) +
                  ", capacity_vph_per_lane: " + exact(c.capacity_vph_per_lane) +
                  ", free_flow_speed_kph: " + exact(c.free_flow_speed_kph) +
                  ", congestion_speed_kph: " + exact(c.congestion_speed_kph);
  if (c.jam_density_vpkm_per_lane != 0)
    t += ", jam_density_vpkm_per_lane: " + exact(c.jam_density_vpkm_per_lane);
  if (c.capacity_drop != 0) t += ", capacity_drop: " + exact(c.capacity_drop);
  return t;
}

void write_by_type(std::ostringstream& y, const std::string& indent, const std::string& key,
                   const std::vector<Profile>& profiles) {
  if (profiles.empty()) return;
  y << indent << key << ":\n";
  for (const Profile& p : profiles) y << indent << "  - " << profile_text(p) << "\n";
}

// A lane choice's `input` and `type` by name; what has no name cannot be written.
std::string lane_choice_names(const Scenario& s, std::size_t q) {
  const LaneChoice& l = s.lane_choices[q];
  auto refuse = [&](const std::string& what) {
    throw InputError("write_scenario_yaml: scenario '" + s.name + "': lane choice " +
                     std::to_string(q) + ": " + what);
  };
  std::string t = "input: ";
  if (l.input == LaneChoice::kFromGeneral) t += "general";
  else if (l.input == LaneChoice::kFromHov) t += "hov";
  else if (l.input >= 0 && l.input < static_cast<int>(s.on_ramps.size()))
    t += quoted(s.on_ramps[static_cast<std::size_t>(l.input)].name);
  else refuse("input " + std::to_string(l.input) + " is neither general, hov nor an on-ramp");
  if (s.vehicle_types.empty()) {
    if (l.type != 0) refuse("type " + std::to_string(l.type) + " without vehicle_types");
  } else if (l.type < 0 || l.type >= static_cast<int>(s.vehicle_types.size())) {
    refuse("type " + std::to_string(l.type) + " is not one of the " +
           std::to_string(s.vehicle_types.size()) + " vehicle types");
  } else {
    t += ", type: " + quoted(s.vehicle_types[static_cast<std::size_t>(l.type)]);
  }
  return t;
}

}  // namespace

void write_scenario_yaml(const Scenario& s, const std::string& path) {
  std::ostringstream y;
  y << "# lwrl freeway scenario (format: envs/scenario/README.md)\n";
  y << "name: " << quoted(s.name) << "\n";
  y << "sim_dt_s: " << exact(s.sim_dt_s) << "\n";
  y << "# " << s.cells.size() << " cells, " << exact(s.length_m()) << " m\n";
  y << "cells:\n";
  for (const Cell& c : s.cells)
    y << "  - {length_m: " << exact(c.length_m) << ", " << fd_text(c) << "}\n";
  y << "mainline_demand_vph: " << profile_text(s.mainline_demand_vph) << "\n";
  if (!s.vehicle_types.empty()) {
    y << "vehicle_types: [";
    for (std::size_t k = 0; k < s.vehicle_types.size(); ++k)
      y << (k ? ", " : "") << quoted(s.vehicle_types[k]);
    y << "]\n";
  }
  write_by_type(y, "", "mainline_demand_by_type_vph", s.mainline_demand_by_type_vph);
  if (std::isfinite(s.day_start_s)) y << "day_start_s: " << exact(s.day_start_s) << "\n";
  if (!s.initial_vehicles.empty()) {
    y << "initial_vehicles: [";
    for (std::size_t i = 0; i < s.initial_vehicles.size(); ++i)
      y << (i ? ", " : "") << exact(s.initial_vehicles[i]);
    y << "]\n";
  }
  y << "on_ramps:" << (s.on_ramps.empty() ? " []" : "") << "\n";
  for (const OnRamp& o : s.on_ramps) {
    y << "  - name: " << quoted(o.name) << "\n";
    y << "    cell: " << o.cell << "\n";
    y << "    metered: " << (o.metered ? "true" : "false") << "\n";
    y << "    capacity_vph: " << exact(o.capacity_vph) << "\n";
    y << "    lanes: " << exact(o.lanes) << "\n";
    if (std::isfinite(o.queue_limit_veh))
      y << "    queue_limit_veh: " << exact(o.queue_limit_veh) << "\n";
    y << "    demand_vph: " << profile_text(o.demand_vph) << "\n";
    write_by_type(y, "    ", "demand_by_type_vph", o.demand_by_type_vph);
    if (!o.exits.empty()) y << "    exits:\n";
    for (const RampExit& e : o.exits)
      y << "      - {off_ramp: " << quoted(e.off_ramp) << ", split: " << profile_text(e.split) << "}\n";
  }
  y << "off_ramps:" << (s.off_ramps.empty() ? " []" : "") << "\n";
  for (const OffRamp& o : s.off_ramps) {
    y << "  - name: " << quoted(o.name) << "\n";
    y << "    cell: " << o.cell << "\n";
    if (std::isfinite(o.capacity_vph)) y << "    capacity_vph: " << exact(o.capacity_vph) << "\n";
    y << "    split: " << profile_text(o.split) << "\n";
  }
  // An HOV cell's length is the mainline cell's beside it (not written).
  if (!s.hov_cells.empty()) y << "hov_cells:\n";
  for (const HovCell& h : s.hov_cells) {
    y << "  - {beside: " << h.beside << ", " << fd_text(h.cell);
    if (h.initial_vehicles != 0) y << ", initial_vehicles: " << exact(h.initial_vehicles);
    y << "}\n";
  }
  if (!s.lane_choices.empty()) y << "lane_choices:\n";
  for (std::size_t q = 0; q < s.lane_choices.size(); ++q)
    y << "  - {node: " << s.lane_choices[q].node << ", " << lane_choice_names(s, q)
      << ", to_hov: " << profile_text(s.lane_choices[q].to_hov) << "}\n";
  atomic_write(path, y.str());
}

}  // namespace lwrl
