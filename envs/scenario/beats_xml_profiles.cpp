// BeATS XML reader: the fundamental-diagram, demand and split-ratio profile sets of the BeATS
// and Sirius layouts, and the demands of all three layouts (beats_xml_reader.hpp).
#include "envs/scenario/beats_xml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace lwrl::beats_detail {

void Reader::store_fd(const pugi::xml_node& at, const std::string& link, const BeatsFd& fd) {
  auto [it, fresh] = net.fd.emplace(link, fd);
  if (!fresh) {
    warn(at, "a second fundamental diagram for link " + link + " replaces the one at line " +
                 std::to_string(it->second.line) + " (BeATS keeps the last one)");
    it->second = fd;
  }
}

// BeATS FundamentalDiagramSet and Sirius FundamentalDiagramProfileSet.
void Reader::read_fd_profiles(const pugi::xml_node& root) {
  for (const char* fdset : {"FundamentalDiagramSet", "FundamentalDiagramProfileSet"}) {
    for (pugi::xml_node p : set(root, fdset).children("fundamentalDiagramProfile")) {
      const std::string link = required(p, {"link_id"});
      const pugi::xml_node d = p.child("fundamentalDiagram");  // the first one (time-invariant)
      if (!d) fail(p, "missing <fundamentalDiagram>");
      BeatsFd fd;
      fd.line = line_of(d);
      double v = maybe_number(d, {"capacity"});
      fd.capacity_vph_per_lane = nan_or(v, flow_vph(v));
      v = maybe_number(d, {"free_flow_speed", "freeflow_speed"});
      fd.free_flow_speed_kph = nan_or(v, speed_kph(v));
      v = maybe_number(d, {"congestion_speed"});
      fd.congestion_speed_kph = nan_or(v, speed_kph(v));
      v = maybe_number(d, {"jam_density", "densityJam"});
      fd.jam_density_vpkm_per_lane = nan_or(v, density_vpkm(v));
      v = maybe_number(d, {"capacity_drop", "capacityDrop"});
      fd.capacity_drop_vph_per_lane = nan_or(v, flow_vph(v));
      store_fd(p, link, fd);
    }
  }
}

// BeATS DemandSet/demandProfile/demand, Sirius DemandProfileSet/demandProfile (values as the
// profile's text) and Aurora DemandProfileSet/demand.
void Reader::read_demands(const pugi::xml_node& root) {
  std::vector<pugi::xml_node> profiles;
  for (pugi::xml_node p : set(root, "DemandSet").children("demandProfile")) profiles.push_back(p);
  for (const char* tag : {"demandProfile", "demand"})
    for (pugi::xml_node p : set(root, "DemandProfileSet").children(tag)) profiles.push_back(p);
  for (pugi::xml_node p : profiles) {
    const std::string link = required(p, {"link_id_org", "link_id", "link_id_origin"});
    Profile prof;
    prof.dt_s = number_or(p, "dt", 300.0);
    prof.start_s = number_or(p, "start_time", 0.0);
    std::vector<std::vector<double>> knob_rows = {{1.0}};
    if (p.attribute("knob")) knob_rows = series(p, p.attribute("knob").value());
    const std::vector<double> knobs = knob_rows.empty() ? std::vector<double>{1.0} : knob_rows[0];
    for (double k : knobs)
      if (!(k >= 0)) fail(p, "knob must be non-negative");
    // Vehicle types: one <demand> child each, or ':'-separated values in one text.
    std::vector<std::vector<double>> rows;
    std::vector<int> type_of;  // per value of a row, its vehicle type
    bool children = false;
    for (pugi::xml_node d : p.children("demand")) {
      children = true;
      const pugi::xml_attribute id = d.attribute("vehicle_type_id");
      type_of.push_back(id ? net.type_index(id.value()) : static_cast<int>(type_of.size()));
      const auto v = series(d, d.child_value());
      for (std::size_t k = 0; k < v.size(); ++k)
        for (double x : v[k])
          if (!(x >= 0) || std::isinf(x))
            fail(d, "value " + std::to_string(k) + ": expected a non-negative number");
      if (rows.empty()) {
        rows = v;
        continue;
      }
      if (v.size() != rows.size() && v.size() != 1 && rows.size() != 1)
        fail(d, "has " + std::to_string(v.size()) + " values, the other vehicle types " +
                    std::to_string(rows.size()));
      if (rows.size() == 1) rows.resize(v.size(), rows[0]);
      for (std::size_t k = 0; k < rows.size(); ++k)
        for (double x : v[v.size() == 1 ? 0 : k]) rows[k].push_back(x);
    }
    if (!children) rows = series(p, p.child_value());
    if (rows.empty()) {
      warn(p, "empty demand profile for link " + link + " ignored");
      continue;
    }
    if (!(prof.dt_s > 0)) fail(p, "dt must be positive");
    if (net.vehicle_types > 1) {
      // One profile per type: the values of that type, times its knob.
      std::vector<Profile> by_type(static_cast<std::size_t>(net.vehicle_types), prof);
      for (std::size_t k = 0; k < rows.size(); ++k) {
        for (Profile& q : by_type) q.values.push_back(0.0);
        for (std::size_t t = 0; t < rows[k].size(); ++t) {
          const int type = children ? type_of[std::min(t, type_of.size() - 1)] : static_cast<int>(t);
          if (type < 0 || type >= net.vehicle_types) continue;
          by_type[static_cast<std::size_t>(type)].values.back() +=
              flow_vph(rows[k][t] * knobs[std::min(t, knobs.size() - 1)]);
        }
      }
      net.demand_by_type_vph[link] = by_type;
    }
    prof = summed(p, rows, knobs, prof);
    if (!net.demand_vph.emplace(link, prof).second)
      fail(p, "second demand profile for link " + link);
    net.demand_line[link] = line_of(p);
  }
}

// Sums the vehicle types of a series, each type times its knob ("1.07:0.8" = one per type).
Profile Reader::summed(const pugi::xml_node& at, const std::vector<std::vector<double>>& rows,
               const std::vector<double>& knobs, Profile p) const {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    double sum = 0;
    for (std::size_t t = 0; t < rows[k].size(); ++t) {
      const double v = rows[k][t];
      if (!(v >= 0) || std::isinf(v))
        fail(at, "value " + std::to_string(k) + ": expected a non-negative number");
      sum += v * knobs[std::min(t, knobs.size() - 1)];
    }
    p.values.push_back(flow_vph(sum));
  }
  return p;
}

BeatsSplit Reader::split_series(const pugi::xml_node& at, const std::string& node, double start,
                        double dt) const {
  BeatsSplit s;
  s.node = node;
  s.start_s = start;
  s.dt_s = dt;
  s.line = line_of(at);
  return s;
}

// A split value: in [0, 1] (1 + 1e-6 taken as 1), or unknown (-1). BeATS takes every value
// that is not a number >= 0 as unknown: -1, NaN and any other negative number; those other
// than -1 are counted for one warning. Above 1 is an error.
double Reader::split_value(const pugi::xml_node& at, double x, std::size_t k) {
  if (std::abs(x + 1) < 1e-9) return -1;
  if (x >= 0 && x <= 1 + 1e-6) return std::min(x, 1.0);
  if (std::isnan(x) || x < 0) {
    if (odd_unknown.count++ == 0) {
      odd_unknown.line = line_of(at);
      odd_unknown.example = x;
    }
    return -1;
  }
  std::ostringstream os;
  os << "value " << k << " is " << x << ": expected a split ratio in [0, 1] or -1 (unknown)";
  fail(at, os.str());
}

void Reader::warn_odd_unknown() {
  if (odd_unknown.count == 0) return;
  std::ostringstream os;
  os << odd_unknown.count << " split ratio value(s) are NaN or negative (first " << odd_unknown.example
     << " here): taken as unknown (-1), as BeATS does";
  net.warnings.push_back(net.at(odd_unknown.line) + ": " + os.str());
}

// BeATS SplitRatioSet/splitRatioProfile and Sirius SplitRatioProfileSet/splitratioProfile.
void Reader::read_split_profiles(const pugi::xml_node& root) {
  std::vector<pugi::xml_node> profiles;
  for (pugi::xml_node p : set(root, "SplitRatioSet").children("splitRatioProfile")) profiles.push_back(p);
  for (pugi::xml_node p : set(root, "SplitRatioProfileSet").children("splitratioProfile"))
    profiles.push_back(p);
  for (pugi::xml_node p : profiles) {
    const std::string node = required(p, {"node_id"});
    const double dt = number_or(p, "dt", 300.0), start = number_or(p, "start_time", 0.0);
    if (!(dt > 0)) fail(p, "dt must be positive");
    for (pugi::xml_node r : p.children("splitratio")) {
      const auto rows = series(r, r.child_value());
      if (rows.empty()) {
        warn(r, "empty <splitratio> from link " + std::string(r.attribute("link_in").value()) +
                    " to link " + r.attribute("link_out").value() + ": taken as unknown (-1)");
        continue;
      }
      const std::size_t types = rows[0].size();
      for (std::size_t t = 0; t < types; ++t) {
        BeatsSplit s = split_series(r, node, start, dt);
        s.link_in = required(r, {"link_in"});
        s.link_out = required(r, {"link_out"});
        s.vehicle_type = r.attribute("vehicle_type_id").value();
        if (types > 1) s.vehicle_type += ":" + std::to_string(t);
        for (std::size_t k = 0; k < rows.size(); ++k)
          s.values.push_back(split_value(r, rows[k][std::min(t, rows[k].size() - 1)], k));
        net.splits.push_back(s);
      }
    }
  }
}
}  // namespace lwrl::beats_detail
