#include "tools/lwrl/progress_bar.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "core/log.hpp"

namespace lwrl::cli {

namespace {
double value(const ProgressRow& r, const char* k) {
  auto it = r.find(k);
  return it == r.end() ? NAN : it->second;
}
std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  const int t = static_cast<int>(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%dh%02dm", t / 3600, (t % 3600) / 60);
  else std::snprintf(b, sizeof b, "%dm%02ds", t / 60, t % 60);
  return b;
}
}  // namespace

ProgressBar::ProgressBar(int first_iteration, int iterations)
    : tty_(::isatty(STDERR_FILENO)), first_(first_iteration), total_(iterations) {}

void ProgressBar::update(const ProgressRow& row) {
  const int itr = static_cast<int>(value(row, "Iteration")) + 1;
  const double t = value(row, "Time");
  if (start_time_ < 0) start_time_ = t - value(row, "ItrTime");
  const double per_itr = (t - start_time_) / std::max(1, itr - first_);
  const double eta = per_itr * (total_ - itr);
  char line[256];
  std::snprintf(line, sizeof line, "itr %d/%d  return %.4g  KL %.3g  %.0f steps/s  ETA %s", itr,
                total_, value(row, "AverageReturn"), value(row, "MeanKL"),
                value(row, "StepsPerSecond"), duration(eta).c_str());
  if (tty_) {
    const int width = 24, done = total_ > 0 ? width * itr / total_ : width;
    std::string bar(done, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %s\033[K", bar.c_str(), line);
    std::fflush(stderr);
  } else {
    log().info("{}", line);
  }
}

void ProgressBar::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace lwrl::cli
