// The BeATS importer: on-ramps, off-ramps, branch exits, merge inflows and their demands.
#include "envs/scenario/beats_importer.hpp"

#include <cmath>
#include <utility>

#include "envs/scenario/validate.hpp"

namespace lwrl::beats_detail {

// Demand of a ramp or of the mainline head: on the link itself, or on the Source link(s)
// ending at its begin node.
Profile Importer::demand_into(const BeatsLink& l, const std::string& begin_node) const {
  Profile p;
  p.values = {0.0};
  int found = 0;
  auto own = net_.demand_vph.find(l.id);
  if (own != net_.demand_vph.end()) {
    p = own->second;
    ++found;
  }
  for (const BeatsLink& src : net_.links) {
    if (src.type != LinkType::Source || src.end_node != begin_node) continue;
    auto it = net_.demand_vph.find(src.id);
    if (it == net_.demand_vph.end()) continue;
    p = it->second;
    ++found;
  }
  if (found > 1) fail(l, "has demand on itself and on the Source link feeding it");
  return p;
}

Profile Importer::mainline_demand() const {
  Profile p = demand_into(*chain_.front(), head_node_);
  for (const BeatsLink& h : net_.links)
    if (hov_beside_.count(h.id) && h.begin_node == head_node_ && net_.demand_vph.count(h.id))
      p = add_profiles(p, net_.demand_vph.at(h.id));
  return p;
}

double Importer::ramp_capacity_vph(const BeatsLink& l) {
  if (!fd_of(l)) no_fd_.push_back(&l);
  const double c = capacity_per_lane(l);
  if (!(c > 0)) fail(l, "ramp capacity must be positive");
  return c * l.lanes;
}

std::vector<const BeatsLink*> Importer::links_from(const std::string& node) const {
  std::vector<const BeatsLink*> out;
  for (const BeatsLink& l : net_.links)
    if (l.begin_node == node && l.type != LinkType::Source) out.push_back(&l);
  return out;
}

// An off-ramp or a branch of the mainline leaving at its begin node: an exit from the cell
// upstream of the node with the node's split ratio (estimated from the link's flow when the
// node gives no known ratio) and the link's capacity (BeATS's default diagram without one).
OffRamp Importer::exit_at(const BeatsLink& l, const std::string& prefix,
                std::map<std::string, NodeSplits>& at_node) {
  OffRamp r;
  r.name = prefix + l.id;
  r.cell = std::max(0, node_boundary_.at(l.begin_node) - 1);
  r.capacity_vph = capacity_per_lane(l) * l.lanes;
  if (!fd_of(l)) no_fd_.push_back(&l);
  if (!at_node.count(l.begin_node)) at_node.emplace(l.begin_node, splits_at(l.begin_node, l.line));
  const NodeSplits& ns = at_node.at(l.begin_node);
  auto est = estimated_.find(l.id);
  r.split = !ns.known && est != estimated_.end() ? est->second : ns.share.at(l.id);
  if (r.split.values.empty()) r.split.values = {0.0};
  const auto unknown = std::count_if(r.split.values.begin(), r.split.values.end(),
                                     [](double v) { return std::isnan(v); });
  if (unknown > 0 && solved_nodes_++ == 0) solved_line_ = l.line;
  solved_ += static_cast<int>(unknown);
  for (double v : r.split.values)
    if (!std::isnan(v) && !(v >= 0 && v <= 1 + 1e-9)) fail(l, "split ratio outside [0, 1]");
  for (double& v : r.split.values) v = std::isnan(v) ? v : std::min(v, 1.0);
  exit_node_[r.name] = l.begin_node;
  exit_line_[r.name] = l.line;
  return r;
}

// Where the file gives split ratios from an on-ramp at a node with off-ramps: the share of
// the ramp's flow that leaves at once by each off-ramp (unknown ones solved by the CTM).
std::vector<RampExit> Importer::ramp_exits(const BeatsLink& on) {
  std::vector<RampExit> exits;
  const std::string& node = on.end_node;
  bool rows = false;
  for (const BeatsSplit& sp : net_.splits) rows = rows || (sp.node == node && sp.link_in == on.id);
  std::vector<NodeLink> outputs;
  bool any_exit = false;
  for (const BeatsLink* o : links_from(node)) {
    outputs.push_back({o->id, capacity_per_lane(*o) * o->lanes, on_chain(*o) || hov_beside_.count(o->id) > 0});
    any_exit = any_exit || (o->type == LinkType::OffRamp && !dropped_.count(o->id));
  }
  if (!rows || !any_exit) return exits;
  const NodeSplits ns = node_splits(net_, node, {{on.id, 1.0}}, outputs, warnings_);
  for (const BeatsLink* o : links_from(node)) {
    if (o->type != LinkType::OffRamp || dropped_.count(o->id)) continue;
    const Profile& p = ns.share.at(o->id);
    if (std::all_of(p.values.begin(), p.values.end(), [](double v) { return v == 0; })) continue;
    exits.push_back({"off_" + o->id, p});
    ++ramp_exit_count_;
    if (ramp_exit_line_ == 0) ramp_exit_line_ = on.line;
  }
  return exits;
}

// An unmetered inflow of link l's capacity into the cell downstream of `node`.
OnRamp Importer::inflow(const std::string& prefix, const BeatsLink& l, const std::string& node,
                        Profile demand, int cells) const {
  OnRamp r;
  r.name = prefix + l.id;
  r.cell = std::min(cells - 1, node_boundary_.at(node));
  r.metered = false;
  r.lanes = l.lanes;
  r.capacity_vph = capacity_per_lane(l) * l.lanes;
  r.demand_vph = std::move(demand);
  return r;
}

// Demand into a merge: on the links of the tree that feeds it, the Source links and the
// on-ramps into that tree (free flow: everything that enters the tree reaches the merge).
Profile Importer::merge_demand(const BeatsLink& m) {
  Profile p;
  p.values = {0.0};
  std::set<std::string> nodes;
  for (const BeatsLink* l : feeding_tree(net_, mainline_, m)) {
    if (auto it = net_.demand_vph.find(l->id); it != net_.demand_vph.end())
      p = add_profiles(p, it->second);
    nodes.insert(l->begin_node);
  }
  for (const BeatsLink& l : net_.links) {
    if (!nodes.count(l.end_node)) continue;
    if (l.type == LinkType::Source || l.type == LinkType::OnRamp)
      if (auto it = net_.demand_vph.find(l.id); it != net_.demand_vph.end())
        p = add_profiles(p, it->second);
    if (l.type == LinkType::OnRamp)
      for (const BeatsLink& src : net_.links)
        if (src.type == LinkType::Source && src.end_node == l.begin_node && net_.demand_vph.count(src.id))
          p = add_profiles(p, net_.demand_vph.at(src.id));
  }
  return p;
}

void Importer::attach_ramps(Scenario& s) {
  const int n = static_cast<int>(s.cells.size());
  std::map<std::string, NodeSplits> at_node;
  for (const BeatsLink& l : net_.links) {
    if (is_mainline(l) || hov_beside_.count(l.id) || dropped_.count(l.id)) continue;
    if (l.type == LinkType::Source) {
      bool feeds = l.end_node == head_node_ || mainline_.off_path_nodes.count(l.end_node) > 0;
      for (const BeatsLink& r : net_.links)
        feeds = feeds || (r.type == LinkType::OnRamp && r.begin_node == l.end_node);
      if (!feeds) fail(l, "Source link does not feed the mainline or an on-ramp");
      continue;
    }
    if (l.type == LinkType::OnRamp) {
      if (!node_x_.count(l.end_node) && mainline_.off_path_nodes.count(l.end_node)) {
        off_path_ramps_.push_back(&l);
        continue;
      }
      if (!node_x_.count(l.end_node))
        fail(l, "on-ramp does not end on the mainline (node " + l.end_node + ")");
      if (node_x_.count(l.begin_node)) fail(l, "on-ramp begins on the mainline");
      if (l.end_node == tail_node_)
        fail(l, "on-ramp merges at the downstream end of the mainline (node " + l.end_node +
                    "): no cell to merge into");
      OnRamp r;
      r.name = "on_" + l.id;
      r.cell = std::min(n - 1, node_boundary_.at(l.end_node));
      r.metered = !net_.has_actuators || net_.actuated_links.count(l.id) > 0;
      r.lanes = l.lanes;
      r.capacity_vph = ramp_capacity_vph(l);
      r.demand_vph = demand_into(l, l.begin_node);
      r.demand_by_type_vph = demand_by_type(l, l.begin_node);
      const std::string problem = profile_problem(r.demand_vph, 0, HUGE_VAL, "demand");
      if (!problem.empty()) fail(l, problem);
      r.exits = ramp_exits(l);
      s.on_ramps.push_back(r);
    } else {  // Off-Ramp
      if (!node_x_.count(l.begin_node) && mainline_.off_path_nodes.count(l.begin_node)) {
        off_path_ramps_.push_back(&l);
        continue;
      }
      if (!node_x_.count(l.begin_node))
        fail(l, "off-ramp does not leave from the mainline (node " + l.begin_node + ")");
      if (l.begin_node == head_node_)
        fail(l, "off-ramp leaves at the upstream end of the mainline (node " + l.begin_node +
                    "): no cell to leave from");
      s.off_ramps.push_back(exit_at(l, "off_", at_node));
    }
  }
  // Branches of the mainline: unmetered exits.
  for (const BeatsLink* b : mainline_.branches) s.off_ramps.push_back(exit_at(*b, "exit_", at_node));
  // Merges into the mainline: unmetered inflows with the demand that feeds them.
  for (const BeatsLink* m : mainline_.merges)
    s.on_ramps.push_back(inflow("merge_", *m, m->end_node, merge_demand(*m), n));
  if (!off_path_ramps_.empty())
    warn(off_path_ramps_.front()->line,
         std::to_string(off_path_ramps_.size()) + " ramp(s) on Freeway links off the mainline (" +
             join_ids(off_path_ramps_) + ") left out; their demand reaches the mainline through "
             "the merge they feed, if any");
  // Mainline demand: on the head link, the Source feeding its upstream node or an HOV link
  // beside it.
  s.mainline_demand_vph = mainline_demand();
  s.mainline_demand_by_type_vph = demand_by_type(*chain_.front(), head_node_);
  for (const BeatsLink& h : net_.links)
    if (hov_beside_.count(h.id) && h.begin_node == head_node_ && net_.demand_by_type_vph.count(h.id))
      for (std::size_t c = 0; c < s.mainline_demand_by_type_vph.size(); ++c)
        s.mainline_demand_by_type_vph[c] =
            add_profiles(s.mainline_demand_by_type_vph[c], net_.demand_by_type_vph.at(h.id)[c]);
  const std::string problem = profile_problem(s.mainline_demand_vph, 0, HUGE_VAL, "demand");
  if (!problem.empty()) fail(*chain_.front(), problem);
  // Demand on a Freeway link inside the mainline enters there: an unmetered inflow into the
  // link's first cell (BeATS adds it to the link's inflow).
  for (const BeatsLink* l : chain_) {
    if (l == chain_.front() || !net_.demand_vph.count(l->id)) continue;
    OnRamp r = inflow("in_", *l, l->begin_node, net_.demand_vph.at(l->id), n);
    const std::string bad = profile_problem(r.demand_vph, 0, HUGE_VAL, "demand");
    if (!bad.empty()) fail(*l, bad);
    warn(net_.demand_line.at(l->id), "demand on Freeway link " + l->id + " inside the mainline "
                                     "enters at its upstream node " + l->begin_node +
                                     ": an unmetered inflow " + r.name);
    s.on_ramps.push_back(r);
  }
}
}  // namespace lwrl::beats_detail
