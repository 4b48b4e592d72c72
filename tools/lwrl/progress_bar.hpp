#pragma once
// Training progress: a one-line bar (iteration, return, KL, ETA) on a terminal, plain log lines
// otherwise (files, CI).
#include <string>

#include "experiments/trainer.hpp"

namespace lwrl::cli {

class ProgressBar {
 public:
  ProgressBar(int first_iteration, int iterations);
  void update(const ProgressRow& row);
  void finish();

 private:
  bool tty_;
  int first_, total_;
  double start_time_ = -1;
};

}  // namespace lwrl::cli
