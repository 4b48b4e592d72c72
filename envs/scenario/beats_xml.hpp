#pragma once
// The parts of a BeATS-family XML scenario that make a freeway corridor,
// read into plain data in Scenario units: lengths in m, speeds km/h, flows veh/h (per lane for
// capacities), densities veh/km (per lane in diagrams, all lanes for initial densities), times s.
// Three layouts are read: BeATS (NetworkSet, FundamentalDiagramSet, DemandSet, SplitRatioSet,
// <link_type>), Sirius 1.0.x (NetworkList, FundamentalDiagramProfileSet, DemandProfileSet,
// SplitRatioProfileSet/splitratioProfile, type= attributes) and Aurora (inline <fd>,
// <splitratios><srm> matrices, <demand> rows). import_beats (beats_import.cpp) builds the
// corridor from it. Errors are InputError "file:line: <element>: what is wrong"; what was
// repaired is a warning "file:line: what was done" in `warnings`.
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// Link types after normalising case and spelling (Freeway/freeway/FW, On-Ramp/onramp/OR, ...).
enum class LinkType { Freeway, Hov, OnRamp, OffRamp, Source, Interconnect, Street };
const char* link_type_name(LinkType t);

struct BeatsLink {
  std::string id;
  LinkType type = LinkType::Freeway;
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

// One split-ratio series from link_in to link_out for one vehicle type: -1 marks an unknown.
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
  std::map<std::string, BeatsFd> fd;           // by link id (the last profile given for it)
  std::map<std::string, Profile> demand_vph;   // by link id, summed over vehicle types
  // With several vehicle types: by link id, one profile per type (vehicle_type_names' order).
  std::map<std::string, std::vector<Profile>> demand_by_type_vph;
  std::map<std::string, int> demand_line;      // by link id, for messages
  std::vector<BeatsSplit> splits;
  std::map<std::string, double> initial_density_vpkm;  // by link id, all lanes
  double initial_density_time_s = 0;           // InitialDensitySet tstamp
  int initial_density_line = 0;
  int vehicle_types = 1, vehicle_types_line = 0;
  std::vector<std::string> vehicle_type_names;
  std::vector<std::string> vehicle_type_ids;   // their id attributes, same order
  // The index of a vehicle type as a split ratio or demand names it (its id; "id:t" or ":t" for
  // the t-th value of a ':'-separated text); 0 where it names none.
  int type_index(const std::string& key) const;
  bool has_actuators = false;                  // an ActuatorSet or ControllerSet names links
  std::set<std::string> actuated_links;        // links with a ramp meter / controller
  std::vector<std::string> warnings;           // repairs, "file:line: what was done"
  std::string at(int line) const { return file + ":" + std::to_string(line); }
};

BeatsNetwork read_beats_xml(const std::string& path);

}  // namespace lwrl
