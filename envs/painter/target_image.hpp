#pragma once
// Target density images rho*(t, x) for the painter env (paper section IV-A, "Inner domain
// control"): rows = time steps, columns = cells, values in [0, 1] (mapped to densities by the
// env). Built-in patterns, or a file: PGM (P2 ascii / P5 binary, value / maxval) or CSV
// (numbers in [0, 1], no header); resampled to the env's grid.
#include <string>
#include <vector>

namespace lwrl::painter {

struct TargetImage {
  int rows = 0, cols = 0;
  std::vector<double> values;  // row-major, rows x cols
  double at(int r, int c) const { return values[static_cast<std::size_t>(r) * cols + c]; }
};

// "pulse": rises downstream (on-ramps add flow), its amplitude pulsing in time;
// "wave": a wave travelling downstream; "blocks": a 2 x 2 checkerboard in (t, x).
// `cycles`: number of time periods over the image.
TargetImage builtin_pattern(const std::string& name, int rows, int cols, double cycles);
const std::vector<std::string>& builtin_pattern_names();

TargetImage read_pgm(const std::string& path);
TargetImage read_csv_image(const std::string& path);
// By extension: .pgm or .csv; InputError naming the file otherwise or when malformed.
TargetImage load_target_image(const std::string& path);
// Bilinear, cell-centred resampling; the identity when the sizes already match.
TargetImage resample(const TargetImage& img, int rows, int cols);

}  // namespace lwrl::painter
