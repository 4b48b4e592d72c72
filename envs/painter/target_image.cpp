#include "envs/painter/target_image.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace lwrl::painter {

namespace {
constexpr double kTwoPi = 6.283185307179586;

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what);
}

// Next whitespace-separated token of a PGM header, skipping '#' comments.
std::string pgm_token(const std::string& data, std::size_t& pos) {
  for (;;) {
    while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
    if (pos < data.size() && data[pos] == '#') {
      while (pos < data.size() && data[pos] != '\n') ++pos;
      continue;
    }
    break;
  }
  const std::size_t start = pos;
  while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
  return data.substr(start, pos - start);
}

int pgm_int(const std::string& path, const std::string& data, std::size_t& pos,
            const std::string& what, int lo, int hi) {
  const std::string t = pgm_token(data, pos);
  char* end = nullptr;
  const long v = t.empty() ? -1 : std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0' || v < lo || v > hi)
    bad(path, "malformed PGM: expected " + what + " in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "], got \"" + t + "\"");
  return static_cast<int>(v);
}
}  // namespace

const std::vector<std::string>& builtin_pattern_names() {
  static const std::vector<std::string> names{"pulse", "wave", "blocks"};
  return names;
}

TargetImage builtin_pattern(const std::string& name, int rows, int cols, double cycles) {
  TargetImage img;
  img.rows = rows; img.cols = cols;
  img.values.resize(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    const double tau = (r + 1.0) / rows;  // time after decision r, as a fraction
    for (int c = 0; c < cols; ++c) {
      const double xi = (c + 0.5) / cols;
      double v = 0;
      if (name == "pulse") v = xi * (0.5 + 0.5 * std::sin(kTwoPi * cycles * tau));
      else if (name == "wave") v = 0.5 + 0.5 * std::sin(kTwoPi * (cycles * tau - xi));
      else if (name == "blocks") v = ((tau <= 0.5) != (xi < 0.5)) ? 1.0 : 0.0;
      else throw InputError("painter: unknown target pattern \"" + name + "\"");
      img.values[static_cast<std::size_t>(r) * cols + c] = v;
    }
  }
  return img;
}

TargetImage read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad(path, "cannot open file");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  const std::string magic = pgm_token(data, pos);
  if (magic != "P2" && magic != "P5")
    bad(path, "malformed PGM: expected magic P2 or P5, got \"" + magic.substr(0, 8) + "\"");
  TargetImage img;
  img.cols = pgm_int(path, data, pos, "a width", 1, 1 << 20);
  img.rows = pgm_int(path, data, pos, "a height", 1, 1 << 20);
  const int maxval = pgm_int(path, data, pos, "a maxval", 1, 65535);
  const std::size_t n = static_cast<std::size_t>(img.rows) * img.cols;
  // Every pixel takes at least one byte (P5) or one digit and a separator (P2): a header that
  // promises more pixels than the file holds is truncated, and must not size the image.
  const std::size_t left = data.size() > pos ? data.size() - pos : 0;
  if (n > (magic == "P2" ? left / 2 + 1 : left))
    bad(path, "malformed PGM: truncated, " + std::to_string(img.cols) + " x " +
                  std::to_string(img.rows) + " pixels in " + std::to_string(left) +
                  " bytes after the header");
  img.values.resize(n);
  if (magic == "P2") {
    for (std::size_t k = 0; k < n; ++k)
      img.values[k] = pgm_int(path, data, pos, "a pixel value", 0, maxval) / double(maxval);
  } else {
    ++pos;  // the single whitespace after maxval
    const std::size_t bytes = maxval < 256 ? 1 : 2;
    if (data.size() < pos + n * bytes)
      bad(path, "malformed PGM: expected " + std::to_string(n * bytes) + " bytes of pixels, got " +
                    std::to_string(data.size() > pos ? data.size() - pos : 0));
    for (std::size_t k = 0; k < n; ++k) {
      const auto* p = reinterpret_cast<const unsigned char*>(data.data() + pos + k * bytes);
      const int v = bytes == 1 ? p[0] : (p[0] << 8) | p[1];
      if (v > maxval) bad(path, "malformed PGM: pixel value above maxval");
      img.values[k] = v / double(maxval);
    }
  }
  return img;
}

TargetImage read_csv_image(const std::string& path) {
  const CsvTable t = read_csv(path, /*has_header=*/false);
  if (t.rows.empty()) bad(path, "expected at least one row of numbers in [0, 1]");
  TargetImage img;
  img.rows = static_cast<int>(t.rows.size());
  img.cols = static_cast<int>(t.rows.front().size());
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) {
      const double v = t.rows[r][c];
      if (!(v >= 0 && v <= 1))
        bad(path, "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) +
                      ": expected a number in [0, 1], got " + format_number(v));
      img.values.push_back(v);
    }
  return img;
}

TargetImage load_target_image(const std::string& path) {
  auto ends = [&](const std::string& e) {
    if (path.size() < e.size()) return false;
    std::string tail = path.substr(path.size() - e.size());
    std::transform(tail.begin(), tail.end(), tail.begin(), ::tolower);
    return tail == e;
  };
  if (ends(".pgm")) return read_pgm(path);
  if (ends(".csv")) return read_csv_image(path);
  bad(path, "expected a .pgm or .csv target image");
}

TargetImage resample(const TargetImage& img, int rows, int cols) {
  TargetImage out;
  out.rows = rows; out.cols = cols;
  out.values.resize(static_cast<std::size_t>(rows) * cols);
  auto coord = [](int i, int n_out, int n_in, int& i0, double& w) {
    double u = (i + 0.5) * n_in / n_out - 0.5;
    u = std::clamp(u, 0.0, static_cast<double>(n_in - 1));
    i0 = std::min(static_cast<int>(u), n_in - 1);
    w = u - i0;
  };
  for (int r = 0; r < rows; ++r) {
    int r0; double wr;
    coord(r, rows, img.rows, r0, wr);
    const int r1 = std::min(r0 + 1, img.rows - 1);
    for (int c = 0; c < cols; ++c) {
      int c0; double wc;
      coord(c, cols, img.cols, c0, wc);
      const int c1 = std::min(c0 + 1, img.cols - 1);
      const double top = (1 - wc) * img.at(r0, c0) + wc * img.at(r0, c1);
      const double bot = (1 - wc) * img.at(r1, c0) + wc * img.at(r1, c1);
      out.values[static_cast<std::size_t>(r) * cols + c] = (1 - wr) * top + wr * bot;
    }
  }
  return out;
}

}  // namespace lwrl::painter
