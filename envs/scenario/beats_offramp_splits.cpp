// The BeATS importer: off-ramp split ratios from the file or from off-ramp flows, composed
// where the re-gridding puts several BeATS nodes on one cell boundary.
#include "envs/scenario/beats_importer.hpp"

#include <cmath>
#include <sstream>

namespace lwrl::beats_detail {

// Split ratios at an off-ramp node: the mainline inputs are the Freeway link and the merged
// HOV links entering it; the outputs every link leaving it.
NodeSplits Importer::splits_at(const std::string& node, int line) {
  std::vector<NodeLink> inputs, outputs;
  for (const BeatsLink& l : net_.links)
    if (l.end_node == node && (on_chain(l) || hov_beside_.count(l.id))) inputs.push_back({l.id, l.lanes});
  for (const BeatsLink* o : links_from(node))
    outputs.push_back({o->id, capacity_per_lane(*o) * o->lanes, on_chain(*o) || hov_beside_.count(o->id) > 0});
  NodeSplits ns = node_splits(net_, node, inputs, outputs, warnings_);
  unknown_filled_ += ns.unknown_filled;
  if (ns.unknown_filled > 0 && unknown_nodes_++ == 0) unknown_line_ = line;
  return ns;
}

// Off-ramps with a demand (off-ramp flows, as for BeATS's split-ratio generator) and no split
// ratios: the split of each step is that flow over the mainline flow reaching the node when
// every demand upstream is served (free flow), at most 1.
void Importer::estimate_offramp_splits() {
  std::vector<const Profile*> all;
  for (const auto& [id, p] : net_.demand_vph) all.push_back(&p);
  if (all.empty()) return;
  Profile grid;
  grid.start_s = all[0]->start_s;
  grid.dt_s = all[0]->dt_s;
  double end = 0;
  for (const Profile* p : all) {
    grid.start_s = std::min(grid.start_s, p->start_s);
    grid.dt_s = std::min(grid.dt_s, p->dt_s);
    end = std::max(end, p->start_s + p->dt_s * p->values.size());
  }
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((end - grid.start_s) / grid.dt_s - 1e-9)));
  auto t_of = [&](std::size_t k) { return grid.start_s + (k + 0.5) * grid.dt_s; };
  const Profile main = mainline_demand();
  std::vector<double> flow(n);
  for (std::size_t k = 0; k < n; ++k) flow[k] = main.at(t_of(k));
  for (const BeatsLink* link : chain_) {
    const std::string& node = link->end_node;
    // Known ratios at the node win over the flows; a node whose ratios are all unknown
    // takes them, as one without ratios does.
    bool splits_given = false;
    for (const BeatsSplit& sp : net_.splits)
      if (sp.node == node)
        for (double v : sp.values) splits_given = splits_given || v >= 0;
    for (const BeatsLink* off : links_from(node)) {
      if (off->type != LinkType::OffRamp || !net_.demand_vph.count(off->id)) continue;
      const int line = net_.demand_line.at(off->id);
      if (splits_given) {
        warn(line, "demand on off-ramp " + off->id + " ignored: node " + node +
                       " has split ratios");
        continue;
      }
      const Profile& d = net_.demand_vph.at(off->id);
      Profile s = grid;
      int clipped = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const double want = d.at(t_of(k));
        double r = flow[k] > 0 ? want / flow[k] : 0.0;
        if (r > 1) ++clipped;
        r = std::min(r, 1.0);
        s.values.push_back(r);
        flow[k] -= r * flow[k];
      }
      std::string msg = "demand on off-ramp " + off->id + " (its flow) turned into split ratios: "
                        "that flow over the free-flow mainline flow reaching node " + node;
      if (clipped > 0) msg += ", capped at 1 at " + std::to_string(clipped) + " step(s)";
      warn(line, msg);
      estimated_[off->id] = s;
    }
    for (const BeatsLink& on : net_.links) {
      const bool ramp = on.type == LinkType::OnRamp && on.end_node == node;
      const bool inflow = is_mainline(on) && on.begin_node == node && net_.demand_vph.count(on.id);
      if (!ramp && !inflow) continue;
      const Profile d = ramp ? demand_into(on, on.begin_node) : net_.demand_vph.at(on.id);
      for (std::size_t k = 0; k < n; ++k) flow[k] += d.at(t_of(k));
    }
  }
}

// Off-ramps of several BeATS nodes that the re-gridding puts on one cell boundary: BeATS
// applies the nodes one after another, so a ramp's share of the boundary's inflow is its
// ratio times what the nodes upstream of it let through, beta_k prod_(g < k) (1 - sum_g beta).
// A step where an upstream ratio is unknown (solved by the CTM) keeps the ratio as given.
void Importer::compose_shared_nodes(Scenario& s) {
  std::map<int, std::vector<OffRamp*>> by_cell;
  for (OffRamp& r : s.off_ramps) by_cell[r.cell].push_back(&r);
  int composed = 0, line = 0;
  for (auto& [cell, ramps] : by_cell) {
    std::map<double, std::vector<OffRamp*>> by_node;  // position of the BeATS node -> ramps
    for (OffRamp* r : ramps) by_node[node_x_.at(exit_node_.at(r->name))].push_back(r);
    if (by_node.size() < 2) continue;
    std::vector<std::vector<Profile>> original;
    for (auto& [x, group] : by_node) {
      original.emplace_back();
      for (OffRamp* r : group) original.back().push_back(r->split);
    }
    std::size_t g = 0;
    for (auto& [x, group] : by_node) {
      if (g > 0) {
        for (OffRamp* r : group) {
          Profile grid = r->split;
          for (std::size_t h = 0; h < g; ++h)
            for (const Profile& p : original[h]) grid = add_profiles(grid, p);  // finest grid
          Profile out = grid;
          for (std::size_t k = 0; k < grid.values.size(); ++k) {
            const double t = grid.start_s + (k + 0.5) * grid.dt_s;
            double pass = 1;
            for (std::size_t h = 0; h < g; ++h) {
              double sum = 0;
              for (const Profile& p : original[h]) sum += p.at(t);
              if (!std::isnan(sum)) pass *= std::max(0.0, 1 - sum);
            }
            out.values[k] = r->split.at(t) * pass;
          }
          r->split = out;
          ++composed;
          if (line == 0) line = exit_line_.at(r->name);
        }
      }
      ++g;
    }
  }
  if (composed > 0)
    warn(line, std::to_string(composed) + " off-ramp(s) leave at a BeATS node that the "
               "re-gridding puts on the same cell boundary as a node upstream: their split "
               "ratios taken times what the upstream node lets through, as BeATS applies them");
}
}  // namespace lwrl::beats_detail
