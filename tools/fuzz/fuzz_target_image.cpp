// libFuzzer target: painter target images (envs/painter/target_image.hpp), the same bytes read
// as PGM and as CSV; an accepted image is resampled to a small grid.
#include <cmath>
#include <cstdlib>

#include "envs/painter/target_image.hpp"
#include "fuzz_input.hpp"

namespace {
void check(const lwrl::painter::TargetImage& img) {
  if (img.rows < 1 || img.cols < 1 ||
      img.values.size() != static_cast<std::size_t>(img.rows) * img.cols)
    std::abort();
  const auto small = lwrl::painter::resample(img, 7, 5);
  for (double v : small.values)
    if (!(v >= 0 && v <= 1)) std::abort();  // values must stay in [0, 1]
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string pgm = lwrl::fuzz::write_input(data, size, "input.pgm");
  lwrl::fuzz::expect_input_error_or_success([&] { check(lwrl::painter::load_target_image(pgm)); });
  const std::string csv = lwrl::fuzz::write_input(data, size, "input.csv");
  lwrl::fuzz::expect_input_error_or_success([&] { check(lwrl::painter::load_target_image(csv)); });
  return 0;
}
