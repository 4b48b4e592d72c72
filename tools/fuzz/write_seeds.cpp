// Seed corpora for the fuzz targets, written at fuzz time (never committed):
//   fuzz_write_seeds <corpus-root>   ->  <root>/{config,scenario_yaml,target_image}/...
// The scenario seeds include the built-in i210e written by write_scenario_yaml; tools/fuzz.sh
// adds the shared BeATS files and the project's experiment YAMLs.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "envs/scenario/builtin.hpp"
#include "envs/scenario/yaml_io.hpp"

namespace fs = std::filesystem;

namespace {
void put(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_write_seeds <corpus-root>\n";
    return 2;
  }
  const fs::path root = argv[1];

  const fs::path sc = root / "scenario_yaml";
  fs::create_directories(sc);
  lwrl::write_scenario_yaml(lwrl::builtin_i210e(), (sc / "i210e.yaml").string());
  put(sc, "cells.yaml",
      "name: tiny\nsim_dt_s: 4\nfd: {lanes: 3, capacity_vph_per_lane: 2000}\n"
      "cells:\n  - {length_m: 200}\n  - {length_m: 250, lanes: 2, capacity_drop: 0.1}\n"
      "  - {length_m: 300, jam_density_vpkm_per_lane: 150}\n"
      "mainline_demand_vph: {start_s: 0, dt_s: 300, values: [3000, 4000]}\n"
      "on_ramps:\n  - {name: a, cell: 1, metered: true, capacity_vph: 1500, queue_limit_veh: 50,\n"
      "     demand_vph: {values: [600]}}\n"
      "off_ramps:\n  - {name: b, cell: 1, split: {dt_s: 600, values: [0.1, 0.2]}}\n");
  put(sc, "links.yaml",
      "sim_dt_s: 5\ncell_length_m: 200\n"
      "links:\n  - {length_m: 1000, lanes: 4}\n  - {length_m: 610, lanes: 3, cells: 2}\n"
      "mainline_demand_vph: {csv: profile.csv, column: demand_vph}\n"
      "on_ramps:\n  - {link: 1, demand_vph: {csv: profile.csv, column: demand_vph}}\n"
      "off_ramps:\n  - {link: 0, split: {csv: profile.csv, column: split}}\n");

  const fs::path cf = root / "config";
  put(cf, "bay_bridge.yaml",
      "env:\n  type: bay_bridge\n  length_mi: 4\n  cells: 20\n  decision_dt_s: 10\n"
      "  substeps: 2\n  road: {diagram: triangular, vf_mph: 60, w_mph: 20}\n"
      "  accidents: {enabled: true, rate_per_h: 2}\n  target_shape: sine\n");
  put(cf, "painter.yaml",
      "env:\n  type: painter\n  cells: 30\n  target_pattern: wave\n  split_ratio: 0.2\n"
      "  road: {diagram: smooth, exponent: 2}\n");
  put(cf, "freeway.yaml",
      "env:\n  type: freeway\n  scenario: i210e\n  decision_dt_s: 32\n  r_min_vph: 180\n"
      "  r_max_vph: [900]\n  reward: outflow_minus_vht\n");
  put(cf, "override.yaml", "#set env.cells=40\nenv: {type: bay_bridge, cells: 10}\n");
  put(cf, "experiment.yaml",
      "name: x\nseed: 1\nalgo: {name: trpo, step_size: 0.01, iterations: 10}\n"
      "policy: {hidden: [32, 32], heads: mwr}\nlist: [{a: 1}, {b: [1, 2]}]\n");

  const fs::path im = root / "target_image";
  put(im, "p2.pgm", "P2\n# a comment\n3 2\n255\n0 128 255\n10 20 30\n");
  put(im, "p5.pgm", std::string("P5 2 2 255\n") + '\x00' + '\x40' + '\x80' + '\xff');
  put(im, "p5_16.pgm", std::string("P5 1 2 1000\n") + '\x03' + '\xe8' + '\x00' + '\x10');
  put(im, "image.csv", "0,0.5,1\n0.25,0.75,0.125\n");
  return 0;
}
