// Reading a BeATS XML scenario (envs/scenario/README.md) with pugixml; units converted to the
// Scenario's: US = miles, mph, veh/h; SI = metres, m/s, veh/s.
#include "envs/scenario/beats_xml.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace lwrl {
namespace {

constexpr double kMile_m = 1609.344;

struct Reader {
  BeatsNetwork& net;
  std::string text;  // the file, for line numbers

  // pugixml's offsets are into its own buffer, which it re-encodes (to UTF-8) when it guesses
  // another encoding: they can lie past the end of `text`, so they are clamped.
  int line_of(std::ptrdiff_t off) const {
    if (off < 0) return 0;
    const std::ptrdiff_t end = std::min<std::ptrdiff_t>(off, static_cast<std::ptrdiff_t>(text.size()));
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
  }
  int line_of(const pugi::xml_node& n) const { return line_of(n.offset_debug()); }
  std::string where(const pugi::xml_node& n) const {
    std::string tag = std::string("<") + n.name();
    if (n.attribute("id")) tag += std::string(" id=\"") + n.attribute("id").value() + "\"";
    return net.at(line_of(n)) + ": " + tag + ">";
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const {
    throw InputError(where(n) + ": " + msg);
  }

  static bool parse_number(std::string s, double& v) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return false;
    s = s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
  }
  // A required numeric attribute.
  double number(const pugi::xml_node& n, const char* attr) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) fail(n, std::string("missing attribute ") + attr);
    double v = 0;
    if (!parse_number(a.value(), v))
      fail(n, std::string("attribute ") + attr + ": expected a number, got \"" + a.value() + "\"");
    return v;
  }
  // An optional numeric attribute: NaN when absent.
  double maybe_number(const pugi::xml_node& n, const char* attr) const {
    return n.attribute(attr) ? number(n, attr) : BeatsFd::kNan;
  }
  std::string required(const pugi::xml_node& n, const char* attr) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a || std::string(a.value()).empty()) fail(n, std::string("missing attribute ") + attr);
    return a.value();
  }
  // "1,2,3" -> {1, 2, 3}
  std::vector<double> series(const pugi::xml_node& n) const {
    std::vector<double> out;
    std::stringstream ss(n.child_value());
    std::string item;
    while (std::getline(ss, item, ',')) {
      double v = 0;
      if (!parse_number(item, v))
        fail(n, "value " + std::to_string(out.size()) + ": expected a number, got \"" + item +
                    "\"");
      out.push_back(v);
    }
    if (out.empty()) fail(n, "expected a comma-separated list of numbers, got nothing");
    return out;
  }

  void read_units(const pugi::xml_node& root) {
    const pugi::xml_node units = root.child("settings").child("units");
    if (!units) return;  // no <units>: US, BeATS's default
    std::string u = units.child_value();
    u.erase(std::remove_if(u.begin(), u.end(), [](char c) { return std::isspace(c); }), u.end());
    if (u == "US") net.us_units = true;
    else if (u == "SI") net.us_units = false;
    else fail(units, "expected US or SI, got \"" + u + "\"");
  }

  double length_m(double v) const { return net.us_units ? v * kMile_m : v; }
  double speed_kph(double v) const { return net.us_units ? v * kMile_m / 1000 : v * 3.6; }
  double flow_vph(double v) const { return net.us_units ? v : v * 3600; }
  double density_vpkm(double v) const { return net.us_units ? v * 1000 / kMile_m : v * 1000; }

  void read_links(const pugi::xml_node& network) {
    const pugi::xml_node list = network.child("LinkList");
    if (!list) fail(network, "missing <LinkList>");
    std::set<std::string> ids;
    for (pugi::xml_node l : list.children("link")) {
      BeatsLink link;
      link.line = line_of(l);
      link.id = required(l, "id");
      if (!ids.insert(link.id).second) fail(l, "duplicate link id");
      link.lanes = number(l, "lanes");
      link.length_m = length_m(number(l, "length"));
      if (!(link.lanes > 0) || std::isinf(link.lanes)) fail(l, "lanes must be positive and finite");
      if (!(link.length_m > 0) || std::isinf(link.length_m))
        fail(l, "length must be positive and finite");
      const pugi::xml_node b = l.child("begin"), e = l.child("end"), t = l.child("link_type");
      if (!b) fail(l, "missing <begin node_id=...>");
      if (!e) fail(l, "missing <end node_id=...>");
      if (!t) fail(l, "missing <link_type name=...>");
      link.begin_node = required(b, "node_id");
      link.end_node = required(e, "node_id");
      link.type = required(t, "name");
      static const std::vector<std::string> kTypes = {"Freeway", "On-Ramp", "Off-Ramp", "Source",
                                                      "Interconnect"};
      if (std::find(kTypes.begin(), kTypes.end(), link.type) == kTypes.end())
        fail(t, "link type \"" + link.type +
                    "\" is not supported (expected Freeway, On-Ramp, Off-Ramp, Source or "
                    "Interconnect)");
      net.links.push_back(link);
    }
    if (net.links.empty()) fail(list, "no <link> elements");
  }

  void read_fds(const pugi::xml_node& root) {
    for (pugi::xml_node p : root.child("FundamentalDiagramSet").children("fundamentalDiagramProfile")) {
      const std::string link = required(p, "link_id");
      const pugi::xml_node d = p.child("fundamentalDiagram");  // the first one (time-invariant)
      if (!d) fail(p, "missing <fundamentalDiagram>");
      BeatsFd fd;
      fd.line = line_of(d);
      auto nan_or = [](double v, double converted) { return std::isnan(v) ? v : converted; };
      double v = maybe_number(d, "capacity");
      fd.capacity_vph_per_lane = nan_or(v, flow_vph(v));
      v = maybe_number(d, "free_flow_speed");
      fd.free_flow_speed_kph = nan_or(v, speed_kph(v));
      v = maybe_number(d, "congestion_speed");
      fd.congestion_speed_kph = nan_or(v, speed_kph(v));
      v = maybe_number(d, "jam_density");
      fd.jam_density_vpkm_per_lane = nan_or(v, density_vpkm(v));
      v = maybe_number(d, "capacity_drop");
      fd.capacity_drop_vph_per_lane = nan_or(v, flow_vph(v));
      if (!net.fd.emplace(link, fd).second) fail(p, "second fundamental diagram for link " + link);
    }
  }

  void read_demands(const pugi::xml_node& root) {
    for (pugi::xml_node p : root.child("DemandSet").children("demandProfile")) {
      std::string link = p.attribute("link_id_org").value();
      if (link.empty()) link = p.attribute("link_id").value();
      if (link.empty()) fail(p, "missing attribute link_id_org");
      Profile prof;
      prof.dt_s = p.attribute("dt") ? number(p, "dt") : 300.0;
      prof.start_s = p.attribute("start_time") ? number(p, "start_time") : 0.0;
      const double knob = p.attribute("knob") ? number(p, "knob") : 1.0;
      if (!(prof.dt_s > 0)) fail(p, "dt must be positive");
      if (!(knob >= 0)) fail(p, "knob must be non-negative");
      // Sum over vehicle types; a single value is a constant and broadcasts.
      for (pugi::xml_node d : p.children("demand")) {
        std::vector<double> v = series(d);
        for (std::size_t k = 0; k < v.size(); ++k)
          if (!(v[k] >= 0) || std::isinf(v[k]))
            fail(d, "value " + std::to_string(k) + ": expected a non-negative number");
        if (prof.values.empty()) {
          prof.values = v;
        } else {
          if (v.size() != prof.values.size() && v.size() != 1 && prof.values.size() != 1)
            fail(d, "has " + std::to_string(v.size()) + " values, the other vehicle types " +
                        std::to_string(prof.values.size()));
          if (prof.values.size() == 1) prof.values.resize(v.size(), prof.values[0]);
          for (std::size_t k = 0; k < prof.values.size(); ++k)
            prof.values[k] += v[v.size() == 1 ? 0 : k];
        }
      }
      if (prof.values.empty()) fail(p, "no <demand> values");
      for (double& x : prof.values) x = flow_vph(x) * knob;
      if (!net.demand_vph.emplace(link, prof).second)
        fail(p, "second demand profile for link " + link);
      net.demand_line[link] = line_of(p);
    }
  }

  void read_splits(const pugi::xml_node& root) {
    for (pugi::xml_node p : root.child("SplitRatioSet").children("splitRatioProfile")) {
      const std::string node = required(p, "node_id");
      const double dt = p.attribute("dt") ? number(p, "dt") : 300.0;
      const double start = p.attribute("start_time") ? number(p, "start_time") : 0.0;
      if (!(dt > 0)) fail(p, "dt must be positive");
      for (pugi::xml_node r : p.children("splitratio")) {
        BeatsSplit s;
        s.node = node;
        s.link_in = required(r, "link_in");
        s.link_out = required(r, "link_out");
        s.vehicle_type = r.attribute("vehicle_type_id").value();
        s.start_s = start;
        s.dt_s = dt;
        s.values = series(r);
        s.line = line_of(r);
        for (std::size_t k = 0; k < s.values.size(); ++k) {
          const double x = s.values[k];
          if (!(x == -1 || (x >= 0 && x <= 1)))
            fail(r, "value " + std::to_string(k) + " is " + std::to_string(x) +
                        ": expected a split ratio in [0, 1] or -1 (fill in)");
        }
        net.splits.push_back(s);
      }
    }
  }

  // Ramp meters: <ActuatorSet><actuator><scenarioElement type="link" id=.../> and controllers'
  // target links in <ControllerSet>.
  void read_actuators(const pugi::xml_node& root) {
    for (const char* set : {"ActuatorSet", "ControllerSet"}) {
      const pugi::xml_node s = root.child(set);
      if (!s) continue;
      for (pugi::xpath_node x : s.select_nodes(".//scenarioElement[@type='link']")) {
        net.has_actuators = true;
        net.actuated_links.insert(x.node().attribute("id").value());
      }
    }
  }
};

}  // namespace

BeatsNetwork read_beats_xml(const std::string& path) {
  BeatsNetwork net;
  net.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  Reader r{net, ss.str()};

  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(r.text.data(), r.text.size());
  if (!ok) {
    throw InputError(net.at(r.line_of(ok.offset)) + ": malformed XML: " + ok.description());
  }
  const pugi::xml_node root = doc.child("scenario");
  if (!root) throw InputError(path + ": not a BeATS scenario (no <scenario> root element)");
  net.name = root.attribute("name").value();
  if (net.name.empty()) net.name = std::filesystem::path(path).stem().string();
  r.read_units(root);

  pugi::xml_node network = root.child("NetworkSet").child("network");
  if (!network) network = root.child("network");
  if (!network) r.fail(root, "missing <NetworkSet><network>");
  if (network.next_sibling("network"))
    r.fail(network.next_sibling("network"), "several networks: import needs exactly one");
  r.read_links(network);
  r.read_fds(root);
  r.read_demands(root);
  r.read_splits(root);
  r.read_actuators(root);
  return net;
}

}  // namespace lwrl
