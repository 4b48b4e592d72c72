#pragma once
// Deterministic evaluation of controllers over K seeds, and the paper's comparison table
// (Table "Aggregated scores"): VHT, VMT, average speed and delay as mean and 95 % interval,
// the change against NoRM and the shares of ALINEA's and of the optimal plan's improvement.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "core/episode.hpp"

namespace lwrl {

struct Interval {
  double mean = 0, half_width = 0;  // mean +- half_width is the 95 % t-interval
};
Interval interval95(const std::vector<double>& x);

struct Evaluation {
  std::string label;
  std::vector<EpisodeResult> episodes;  // the first one is recorded (time series)
};

// Runs `episodes` episodes with seeds seed, seed+1, ...; the first is recorded.
Evaluation evaluate(const EnvFactory& factory, Controller& controller, int episodes,
                    uint64_t seed);

struct ComparisonRow {
  std::string label;
  Interval ret, vht{NAN, NAN}, vmt{NAN, NAN}, speed{NAN, NAN}, delay{NAN, NAN};
  bool traffic = false;
  double vht_change_pct = NAN, vmt_change_pct = NAN;  // against NoRM
  Interval vht_change_paired{NAN, NAN};  // % per evaluation day against NoRM, paired
  double share_of_alinea_vht = NAN, share_of_alinea_vmt = NAN;  // (NoRM - x) / (NoRM - ALINEA)
  double share_of_optimal_vht = NAN;  // (NoRM - x) / (NoRM - Optimal), with an "Optimal" row
};

std::vector<ComparisonRow> compare(const std::vector<Evaluation>& evals);
std::string format_table(const std::vector<ComparisonRow>& rows);    // aligned text
std::string format_markdown(const std::vector<ComparisonRow>& rows);
void write_comparison_csv(const std::vector<ComparisonRow>& rows, const std::string& path);
// Writes <dir>/<label>_trace.csv and <label>_timespace.csv of each evaluation's first episode.
void write_evaluation_traces(const std::vector<Evaluation>& evals, const std::string& dir);

}  // namespace lwrl
