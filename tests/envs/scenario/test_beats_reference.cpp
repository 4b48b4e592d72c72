// lwrl's CTM against BeATS runs of the same files (reference outputs in
// $LWRL_BEATS_DIR/reference, else the default BeATS folder of tests/support; skipped when absent):
// the unmetered day, 12:00-16:00, of the 210E file and of the I-680 N file (mainline + HOV
// lanes, HOV cells of their own with SOVs barred from them from 14:55): VHT and VMT within 1 %,
// the 5-minute density field within a relative RMS bound, the start of congestion within 10 min.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/yaml_io.hpp"
#include "tests/envs/scenario/beats_reference.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {

struct Case {
  const char* file;  // under the BeATS folder
  const char* stem;  // of the reference files
  bool with_hov;
  double to_s;       // end of the checked window (from 12:00)
  double max_rms;    // bound on the density field's relative RMS difference
  BeatsRegrid regrid = BeatsRegrid::uniform;
};

void compare(const Case& c) {
  const std::string xml = lwrl::testing::beats_file(c.file);
  const std::string ref_dir = lwrl::testing::beats_file(std::string("reference/") + c.stem + "_links.csv");
  if (xml.empty() || ref_dir.empty()) GTEST_SKIP() << c.file << " or its BeATS reference is absent";
  const auto ref = lwrl::testing::read_reference(fs::path(ref_dir).parent_path().string(), c.stem,
                                                 c.with_hov);
  std::vector<std::string> warnings;
  BeatsImportOptions o;
  o.regrid = c.regrid;
  // LWRL_REFERENCE_HOV=merged: the HOV lanes merged into the mainline, to measure what that costs.
  if (const char* h = std::getenv("LWRL_REFERENCE_HOV"); h && std::string(h) == "merged")
    o.hov = BeatsHov::merged;
  if (const char* r = std::getenv("LWRL_REFERENCE_REGRID"); r && std::string(r) == "per_link")
    o.regrid = BeatsRegrid::per_link;
  if (const char* l = std::getenv("LWRL_REFERENCE_CELL_M")) o.cell_length_m = std::atof(l);
  const Scenario s = import_beats(xml, o, &warnings);
  const auto day = lwrl::testing::lwrl_day(s, ref);
  const double dvht = day.vht_veh_h / ref.vht_veh_h - 1, dvmt = day.vmt_veh_mi / ref.vmt_veh_mi - 1;
  const double from = 12 * 3600.0, to = c.to_s;
  const double win_vht = lwrl::testing::field_vht(day.field, from, to);
  const double win_ref = lwrl::testing::field_vht(ref.beats, from, to);
  const double rms = lwrl::testing::relative_rms(day.field, ref.beats, ref, from, to);
  const double rms_day = lwrl::testing::relative_rms(day.field, ref.beats, ref, from, 16 * 3600.0);
  const double start_l = lwrl::testing::congestion_start_s(day.field, day.critical_veh, 1.05);
  const double start_b = lwrl::testing::congestion_start_s(ref.beats, day.critical_veh, 1.05);
  std::printf("%s, 12:00-16:00: VHT %.1f (BeATS %.1f, %+.2f %%), VMT %.0f (BeATS %.0f, %+.2f %%), "
              "density RMS %.1f %% of the mean; congestion from %.0f s (BeATS %.0f s); up to %.0f s: "
              "VHT %.1f (BeATS %.1f, %+.2f %%), density RMS %.1f %%\n",
              c.stem, day.vht_veh_h, ref.vht_veh_h, 100 * dvht, day.vmt_veh_mi, ref.vmt_veh_mi,
              100 * dvmt, 100 * rms_day, start_l, start_b, to, win_vht, win_ref,
              100 * (win_vht / win_ref - 1), 100 * rms);
  // LWRL_REFERENCE_OUT=DIR writes lwrl's field on the reference's links, to study a gap.
  if (const char* out = std::getenv("LWRL_REFERENCE_OUT")) {
    std::FILE* f = std::fopen((std::string(out) + "/" + c.stem + "_lwrl_vehicles_5min.csv").c_str(), "w");
    for (std::size_t i = 0; f && i < day.field.veh.size(); ++i) {
      std::fprintf(f, "%.0f", day.field.interval_start_s[i]);
      for (double v : day.field.veh[i]) std::fprintf(f, ",%.6f", v);
      std::fprintf(f, "\n");
    }
    if (f) std::fclose(f);
    write_scenario_yaml(s, std::string(out) + "/" + c.stem + "_scenario.yaml");
    for (const std::string& w : warnings) std::printf("warning: %s\n", w.c_str());
    std::FILE* r = std::fopen((std::string(out) + "/" + c.stem + "_lwrl_ramps.csv").c_str(), "w");
    for (const auto& [name, v] : day.off_veh) std::fprintf(r, "%s,%.3f\n", name.c_str(), v);
    for (const auto& [name, v] : day.on_veh) std::fprintf(r, "%s,%.3f\n", name.c_str(), v);
    std::fclose(r);
  }
  if (to >= 16 * 3600.0) {
    EXPECT_LT(std::abs(dvht), 0.01) << c.stem;
    EXPECT_LT(std::abs(dvmt), 0.01) << c.stem;
  }
  EXPECT_LT(std::abs(win_vht / win_ref - 1), 0.01) << c.stem;
  EXPECT_LT(rms, c.max_rms) << c.stem;
  if (start_b >= 0 || start_l >= 0) EXPECT_LE(std::abs(start_l - start_b), 600) << c.stem;
}

}  // namespace

TEST(BeatsReference, I210eDayMatchesBeats) {
  compare({"210E_generated.xml", "210E", false, 16 * 3600.0, 0.10});
}

// On the per-link grid (every link's own lanes) the density field is within 10 % (4.5 %).
TEST(BeatsReference, I680nDayMatchesBeats) {
  compare({"corpus/ggomes__L0-planning__config__680N_+HOV+Aux_2013__680N_hov_aux_sr.xml",
           "680N_hov_aux_sr", true, 16 * 3600.0, 0.10, BeatsRegrid::per_link});
}

// The uniform 200 m grid (the default) gives each cell the lanes of the link covering most of
// it, which smears I-680 N's auxiliary lanes: the density field is 11.8 % off, VHT and VMT
// within 1 % (docs/ctm.md); 12.5 % guards against a regression.
TEST(BeatsReference, I680nDayOnTheUniformGridMatchesBeatsTotals) {
  compare({"corpus/ggomes__L0-planning__config__680N_+HOV+Aux_2013__680N_hov_aux_sr.xml",
           "680N_hov_aux_sr", true, 16 * 3600.0, 0.125});
}
