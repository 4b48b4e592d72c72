// Painter env: spec (one action per on-ramp, every 3 cells), target images (built-ins, PGM P2/P5
// and CSV files resampled to the grid, malformed files named in the error), the reward against
// a hand computation, conservation and bounds, clipping and NaN, determinism.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "envs/painter/painter.hpp"

using namespace lwrl;

namespace {
PainterConfig from_yaml(const std::string& text) {
  auto c = Config::from_string(text, "exp.yaml");
  auto p = PainterConfig::read(c.section("env"));
  c.finish();
  return p;
}
std::string error_of(const std::string& text) {
  return lwrl::testing::input_error_of([&] { from_yaml(text); });
}
std::string write(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}
}  // namespace

TEST(Painter, SpecFromTypeOnly) {
  Painter env(from_yaml("env:\n  type: painter\n"));
  EXPECT_EQ(env.spec().controlled_cells, (std::vector<int>{1, 4, 7, 10, 13, 16, 19, 22, 25, 28}));
  EXPECT_EQ(env.spec().act_size(), 10u);
  EXPECT_EQ(env.spec().obs_size(), 31u);  // densities + time
  EXPECT_EQ(env.densities().size(), 30u);
}

TEST(Painter, RewardIsMinusSquaredNormalisedError) {
  auto cfg = from_yaml("env:\n  target_pattern: wave\n  road: {vf_spread: 0}\n");
  Painter a(cfg);
  std::vector<float> obs(a.spec().obs_size()), act(a.spec().act_size(), 800.0f);
  a.reset(3, obs);
  for (int k = 0; k < 5; ++k) {
    const auto r = a.step(act, obs);
    const auto t = a.target_row(k);
    double sq = 0;
    for (int i = 0; i < 30; ++i) {
      EXPECT_NEAR(obs[i], a.densities()[i] / 1000.0, 1e-6);
      sq += std::pow(obs[i] - t[i] / 1000.0, 2);
    }
    EXPECT_NEAR(r.reward, -sq, 1e-5);
    EXPECT_NEAR(obs[30], (k + 1.0) / cfg.horizon, 1e-6);
  }
}

TEST(Painter, CsvAndPgmImagesMatchTheSameData) {
  // A 2 x 3 image given three ways; resampled to the same grid they must agree exactly.
  const std::string csv = write("img.csv", "0,0.5,1\n1,0.5,0\n");
  const std::string p2 = write("img.pgm", "P2\n# comment\n3 2\n2\n0 1 2\n2 1 0\n");
  std::string p5 = "P5\n3 2\n2\n";
  for (unsigned char v : {0, 1, 2, 2, 1, 0}) p5.push_back(static_cast<char>(v));
  const std::string p5path = write("img5.pgm", p5);
  const auto a = painter::resample(painter::load_target_image(csv), 8, 9);
  const auto b = painter::resample(painter::load_target_image(p2), 8, 9);
  const auto c = painter::resample(painter::load_target_image(p5path), 8, 9);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.values, c.values);
  // Same size: identity. Corners of a larger grid clamp to the corner pixels.
  const auto same = painter::resample(painter::load_target_image(csv), 2, 3);
  EXPECT_EQ(same.values, (std::vector<double>{0, 0.5, 1, 1, 0.5, 0}));
  EXPECT_DOUBLE_EQ(a.at(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(a.at(7, 0), 1.0);
  // Bilinear between pixels: the middle row of the output sits halfway between the two rows.
  const auto mid = painter::resample(painter::load_target_image(csv), 3, 3);
  EXPECT_DOUBLE_EQ(mid.at(1, 0), 0.5);
  // The env reads it through the configuration.
  Painter env(from_yaml("env:\n  target_pattern: file\n  target_file: " + csv +
                        "\n  target_low: 0\n  target_high: 1\n  horizon: 2\n  cells: 3\n"
                        "  length_mi: 0.6\n  ramp_spacing: 1\n  first_ramp_cell: 0\n"));
  EXPECT_NEAR(env.target_row(1)[0], 1000.0, 1e-9);
  EXPECT_NEAR(env.target_row(0)[2], 1000.0, 1e-9);
}

TEST(Painter, MalformedImagesNameTheFile) {
  const std::string bad_csv = write("bad.csv", "0,0.5\n0.2,abc\n");
  const std::string out_of_range = write("range.csv", "0,2\n");
  const std::string bad_pgm = write("bad.pgm", "P2\n3 2\n255\n0 1 2\n3\n");
  const std::string bad_magic = write("magic.pgm", "P6\n1 1\n255\n\xff");
  for (const auto& p : {bad_csv, out_of_range, bad_pgm, bad_magic}) {
    const std::string m = error_of("env:\n  target_pattern: file\n  target_file: " + p + "\n");
    EXPECT_NE(m.find(p), std::string::npos) << m;
    EXPECT_NE(m.find("env.target_file"), std::string::npos) << m;
  }
  EXPECT_NE(error_of("env:\n  target_pattern: file\n  target_file: x.txt\n").find(".pgm or .csv"),
            std::string::npos);
  EXPECT_NE(error_of("env:\n  target_pattern: nope\n").find("pulse"), std::string::npos);
}

TEST(Painter, ConservesVehiclesWithinBoundsWithAccidents) {
  auto cfg = from_yaml("env:\n  accidents: {enabled: true, rate_per_h: 30}\n");
  Painter env(cfg);
  std::vector<float> obs(env.spec().obs_size()), act(env.spec().act_size());
  Rng rng(1);
  long steps = 0;
  while (steps < 20000) {
    env.reset(steps, obs);
    const double start = env.metrics().vehicles_mainline;
    for (;;) {
      for (auto& a : act) a = static_cast<float>(rng.uniform(-500, 4000));
      const auto r = env.step(act, obs);
      ++steps;
      for (double d : env.densities()) {
        ASSERT_GE(d, -1e-9);
        ASSERT_LE(d, 1000 * (1 + 1e-9));  // rho_jam is not randomised by default
      }
      if (r.done()) break;
    }
    // Vehicles on the road change exactly by what entered minus what left (both exits).
    const auto m = env.metrics();
    EXPECT_GT(env.vehicles_in(), 0);
    EXPECT_NEAR(m.vehicles_mainline, start + env.vehicles_in() - m.vehicles_out,
                1e-9 * (start + env.vehicles_in()));
  }
}

TEST(Painter, ClipsActionsRejectsNaNAndIsDeterministic) {
  auto cfg = from_yaml("env:\n  target_pattern: blocks\n");
  Painter a(cfg), b(cfg);
  std::vector<float> oa(a.spec().obs_size()), ob(oa.size());
  std::vector<float> big(a.spec().act_size(), 1e9f), cap(a.spec().act_size(), 3000.0f);
  a.reset(9, oa);
  b.reset(9, ob);
  for (int k = 0; k < 10; ++k) {
    const auto ra = a.step(big, oa), rb = b.step(cap, ob);
    EXPECT_EQ(ra.reward, rb.reward);
    EXPECT_EQ(oa, ob);
  }
  big[3] = std::nanf("");
  EXPECT_THROW(a.step(big, oa), InputError);
}
