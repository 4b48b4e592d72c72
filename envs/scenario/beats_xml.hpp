#pragma once
// The parts of a BeATS XML scenario that make a freeway corridor (envs/scenario/README.md), read
// into plain data in Scenario units: lengths in m, speeds km/h, flows veh/h (per lane for
// capacities), densities veh/km/lane, times s. import_beats (beats_import.cpp) builds the
// corridor from it. Every error is an InputError "file:line: <element>: what is wrong".
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

struct BeatsLink {
  std::string id, type;  // type: Freeway, On-Ramp, Off-Ramp, Source or Interconnect
  double lanes = 0, length_m = 0;
  std::string begin_node, end_node;
  int line = 0;
};

// A fundamental diagram as given; NaN where the file leaves the attribute out (or says NaN).
struct BeatsFd {
  static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  double capacity_vph_per_lane = kNan, free_flow_speed_kph = kNan, congestion_speed_kph = kNan;
  double jam_density_vpkm_per_lane = kNan, capacity_drop_vph_per_lane = kNan;
  int line = 0;
};

// One <splitratio> series: -1 marks a value to fill in.
struct BeatsSplit {
  std::string node, link_in, link_out, vehicle_type;
  double start_s = 0, dt_s = 300;
  std::vector<double> values;
  int line = 0;
};

struct BeatsNetwork {
  std::string file, name;
  bool us_units = true;
  std::vector<BeatsLink> links;
  std::map<std::string, BeatsFd> fd;           // by link id (first diagram of its profile)
  std::map<std::string, Profile> demand_vph;   // by link id, summed over vehicle types
  std::map<std::string, int> demand_line;      // by link id, for messages
  std::vector<BeatsSplit> splits;
  bool has_actuators = false;                  // an ActuatorSet or ControllerSet names links
  std::set<std::string> actuated_links;        // links with a ramp meter / controller
  std::string at(int line) const { return file + ":" + std::to_string(line); }
};

BeatsNetwork read_beats_xml(const std::string& path);

}  // namespace lwrl
