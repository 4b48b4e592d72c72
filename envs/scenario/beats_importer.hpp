#pragma once
// The BeATS importer's working state (import_beats, beats_import.hpp): one Importer per file,
// its steps in files of their own: the mainline and its cells (beats_import.cpp), HOV lanes and
// diagrams (beats_hov.cpp), ramps, exits and merges (beats_ramps.cpp), off-ramp split ratios
// (beats_offramp_splits.cpp). Internal to envs/scenario.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/beats_splits.hpp"
#include "envs/scenario/beats_topology.hpp"
#include "envs/scenario/beats_xml.hpp"

namespace lwrl::beats_detail {

// BeATS defaults: vf 60 mph, w 20 mph, capacity 2400 veh/h/lane.
inline constexpr double kDefaultCapacity_vph = 2400.0;
inline constexpr double kDefaultFreeFlow_kph = 60 * 1.609344;
inline constexpr double kDefaultCongestion_kph = 20 * 1.609344;

std::string join_ids(const std::vector<const BeatsLink*>& links, std::size_t at_most = 8);

inline bool is_mainline(const BeatsLink& l) { return is_mainline_link(l); }

// a + b on a common grid (the finer step, from the earlier start to the later end).
Profile add_profiles(const Profile& a, const Profile& b);

class Importer {
 public:
  Importer(const BeatsNetwork& net, const BeatsImportOptions& opt)
      : net_(net), opt_(opt), warnings_(net.warnings) {}
  Scenario run();

  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string type_counts() const;
  void find_chain();
  void make_cells(Scenario& s);
  void initial_state(Scenario& s);
  void summary_warnings();
  void classify_links();
  Cell link_diagram(const BeatsLink& l);
  Cell link_cell(std::size_t k);
  Cell merge_hov(Cell c, const BeatsLink& l, const std::vector<const BeatsLink*>& beside);
  // HOV lanes as a lane group of their own (beats_lane_groups.cpp).
  bool lane_groups() const;
  void make_hov_cells(Scenario& s);
  void make_lane_choices(Scenario& s);
  std::vector<Profile> demand_by_type(const BeatsLink& l, const std::string& begin_node) const;
  const BeatsSplit* split_of(const std::string& node, const std::string& in,
                             const std::string& out, int type);
  Cell one_wave_speed(Cell c, const BeatsLink& l);
  Profile demand_into(const BeatsLink& l, const std::string& begin_node) const;
  Profile mainline_demand() const;
  double ramp_capacity_vph(const BeatsLink& l);
  std::vector<const BeatsLink*> links_from(const std::string& node) const;
  OffRamp exit_at(const BeatsLink& l, const std::string& prefix,
                  std::map<std::string, NodeSplits>& at_node);
  std::vector<RampExit> ramp_exits(const BeatsLink& on);
  Profile merge_demand(const BeatsLink& m);
  OnRamp inflow(const std::string& prefix, const BeatsLink& l, const std::string& node,
                Profile demand, int cells) const;
  void attach_ramps(Scenario& s);
  NodeSplits splits_at(const std::string& node, int line);
  void estimate_offramp_splits();
  void compose_shared_nodes(Scenario& s);
  // Steps of run(), in its order: the mainline and its cells (beats_import.cpp), HOV lanes and
  // diagrams (beats_hov.cpp), off-ramp splits (beats_offramp_splits.cpp), ramps (beats_ramps.cpp).
  [[noreturn]] void not_corridor(int line, const std::string& why) const {
    throw InputError(net_.at(line) + ": not a linear corridor: " + why);
  }
  [[noreturn]] void fail(const BeatsLink& l, const std::string& msg) const {
    throw InputError(net_.at(l.line) + ": <link id=\"" + l.id + "\">: " + msg);
  }
  void warn(int line, const std::string& msg) { warnings_.push_back(net_.at(line) + ": " + msg); }

  const BeatsFd* fd_of(const BeatsLink& l) const {
    auto it = net_.fd.find(l.id);
    return it == net_.fd.end() ? nullptr : &it->second;
  }
  double capacity_per_lane(const BeatsLink& l) const {
    const BeatsFd* f = fd_of(l);
    return f && !std::isnan(f->capacity_vph_per_lane) ? f->capacity_vph_per_lane : kDefaultCapacity_vph;
  }

  const BeatsNetwork& net_;
  const BeatsImportOptions& opt_;
  std::vector<std::string> warnings_;
  bool on_chain(const BeatsLink& l) const {
    return std::find(chain_.begin(), chain_.end(), &l) != chain_.end();
  }

  BeatsMainline mainline_;
  std::vector<const BeatsLink*> chain_, no_fd_, wave_repaired_, off_path_ramps_;
  std::map<std::string, std::string> exit_node_;  // off-ramp name -> BeATS node it leaves at
  std::map<std::string, int> exit_line_;          // off-ramp name -> line of its link
  std::set<std::string> hov_beside_, dropped_;   // HOV links beside the mainline; left out
  std::vector<const BeatsLink*> hov_links_;       // HOV links beside, upstream to downstream
  std::vector<const BeatsLink*> hov_cell_link_;   // per HOV cell, its link
  // The file's split series by node, link_in, link_out and type index (built on first use).
  std::map<std::string, const BeatsSplit*> split_index_;
  std::map<std::size_t, std::vector<const BeatsLink*>> hov_over_;  // chain index -> HOV beside
  std::map<std::string, Profile> estimated_;    // off-ramp -> split from its flow
  std::map<std::string, double> node_x_;        // mainline node -> position (m)
  std::map<std::string, int> node_boundary_;    // mainline node -> cell boundary index
  std::string head_node_, tail_node_;
  double dx_ = 0;
  int unknown_filled_ = 0, unknown_nodes_ = 0, unknown_line_ = 0;
  int solved_ = 0, solved_nodes_ = 0, solved_line_ = 0;
  int ramp_exit_count_ = 0, ramp_exit_line_ = 0;
};

}  // namespace lwrl::beats_detail
