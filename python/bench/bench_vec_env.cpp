// The C++ reference of python/bench.py: a VecEnv of an experiment's env stepped with constant
// actions (every element at the middle of its bounds), env steps per second of wall time.
//   bench_vec_env EXP.yaml [num_envs=8] [num_threads=2] [steps=400] [repeats=3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/vec_env.hpp"
#include "envs/registry.hpp"

int main(int argc, char** argv) {
  using namespace lwrl;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_vec_env EXP.yaml [num_envs] [num_threads] [steps] [repeats]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int n = argc > 2 ? std::atoi(argv[2]) : 8;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 400;
  const int repeats = argc > 5 ? std::atoi(argv[5]) : 3;
  try {
    const Config c = Config::load_file(path);
    std::string dir = std::filesystem::path(path).parent_path().string();
    VecEnv v(make_env_factory(c.section("env"), dir.empty() ? "." : dir), n, threads);
    const Box& box = v.spec().action;
    std::vector<float> actions(n * box.size());
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const std::size_t j = i % box.size();
      actions[i] = 0.5f * (box.low[j] + box.high[j]);
    }
    double best = 0;
    for (int r = 0; r < repeats; ++r) {
      v.reset(0);
      const auto t0 = std::chrono::steady_clock::now();
      for (int s = 0; s < steps; ++s) v.step(actions);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double sps = n * steps / dt;
      best = std::max(best, sps);
      std::printf("repeat %d: %.0f env steps/s\n", r, sps);
    }
    std::printf("C++ VecEnv %s: %d envs, %d threads, %d steps: best %.0f env steps/s\n",
                v.spec().name.c_str(), n, threads, steps, best);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
