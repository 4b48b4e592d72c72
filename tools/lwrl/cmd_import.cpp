// lwrl import FILE.xml -o scenario.yaml: a BeATS scenario in lwrl's YAML form.
#include <iostream>
#include <string>
#include <vector>

#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/yaml_io.hpp"
#include "tools/lwrl/commands.hpp"

namespace lwrl::cli {

namespace {
struct ImportArgs {
  std::string xml, out;
  BeatsImportOptions options;
  std::string regrid = "uniform";
  std::string hov = "lane_group";
};

int import_cmd(ImportArgs a) {
  a.options.regrid = a.regrid == "per_link" ? BeatsRegrid::per_link : BeatsRegrid::uniform;
  a.options.hov = a.hov == "merged" ? BeatsHov::merged : BeatsHov::lane_group;
  std::vector<std::string> repairs;
  const Scenario s = import_beats(a.xml, a.options, &repairs);
  for (const std::string& r : repairs) std::cerr << "warning: " << r << "\n";
  write_scenario_yaml(s, a.out);
  std::cout << "wrote " << a.out << ": " << s.cells.size() << " cells, " << s.length_m() / 1000
            << " km, ";
  if (!s.hov_cells.empty())
    std::cout << s.hov_cells.size() << " HOV cells beside them, " << s.vehicle_types.size()
              << " vehicle types, ";
  std::cout << s.on_ramps.size() << " on-ramps, " << s.off_ramps.size()
            << " off-ramps; " << repairs.size() << " repair(s), each a warning above\n";
  return 0;
}
}  // namespace

void add_import(CLI::App& app, Action& run) {
  auto a = std::make_shared<ImportArgs>();
  auto* c = app.add_subcommand("import", "Import a BeATS XML scenario into lwrl's YAML form");
  c->add_option("xml", a->xml, "BeATS scenario XML")->required()->check(CLI::ExistingFile);
  c->add_option("-o,--out", a->out, "Scenario YAML to write")->required();
  c->add_option("--cell-length", a->options.cell_length_m, "Target cell length (m)")
      ->check(CLI::PositiveNumber);
  c->add_option("--dt", a->options.sim_dt_s, "Simulation step (s)")->check(CLI::PositiveNumber);
  c->add_option("--regrid", a->regrid, "uniform (the paper's grid) or per_link")
      ->check(CLI::IsMember({"uniform", "per_link"}));
  c->add_option("--hov", a->hov,
                "HOV links beside the mainline: lane_group (lanes of their own, as BeATS runs "
                "them) or merged (into the mainline cells, one vehicle type)")
      ->check(CLI::IsMember({"lane_group", "merged"}));
  c->add_option("--mainline-start", a->options.mainline_start,
                "Link id the mainline starts with, where the Freeway links branch or merge "
                "(default: the longest path)");
  c->add_option("--mainline-end", a->options.mainline_end,
                "Link id the mainline ends with (default: the longest path)");
  c->callback([a, &run] { run = [a] { return import_cmd(*a); }; });
}

}  // namespace lwrl::cli
