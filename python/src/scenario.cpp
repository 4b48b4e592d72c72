// BeATS import from Python: lwrl.import_beats(xml, out_yaml) as `lwrl import` does.
#include "bindings.hpp"
#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/yaml_io.hpp"

namespace lwrl::py {

namespace {
pyb::dict import_beats_file(const std::string& xml, const std::string& out, double cell_length_m,
                            double sim_dt_s, const std::string& regrid) {
  if (regrid != "uniform" && regrid != "per_link")
    throw InputError("regrid: expected uniform or per_link, got \"" + regrid + "\"");
  if (!(cell_length_m > 0)) throw InputError("cell_length_m: expected a positive number");
  if (!(sim_dt_s > 0)) throw InputError("sim_dt_s: expected a positive number");
  BeatsImportOptions o;
  o.cell_length_m = cell_length_m;
  o.sim_dt_s = sim_dt_s;
  o.regrid = regrid == "per_link" ? BeatsRegrid::per_link : BeatsRegrid::uniform;
  Scenario s;
  {
    pyb::gil_scoped_release released;
    s = import_beats(xml, o);
    if (!out.empty()) write_scenario_yaml(s, out);
  }
  pyb::dict d;
  d["name"] = s.name;
  d["cells"] = s.cells.size();
  d["length_km"] = s.length_m() / 1000.0;
  d["on_ramps"] = s.on_ramps.size();
  d["off_ramps"] = s.off_ramps.size();
  d["sim_dt_s"] = s.sim_dt_s;
  return d;
}
}  // namespace

void bind_scenario(pyb::module_& m) {
  using namespace pybind11::literals;
  m.def("import_beats", &import_beats_file, "xml"_a, "out"_a = "", "cell_length_m"_a = 200.0,
        "sim_dt_s"_a = 4.0, "regrid"_a = "uniform",
        "Imports a BeATS XML scenario; writes lwrl's scenario YAML to `out` when given and "
        "returns a summary (cells, length_km, on_ramps, off_ramps)");
}

}  // namespace lwrl::py
