#pragma once
// Shared declarations of the lwrl Python module: the vector env that the controllers and the
// policies act on, and the registration function of each part.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/vec_env.hpp"

namespace lwrl::py {

namespace pyb = pybind11;

// What lwrl.make resolved: the env factory, the seed and threads to default to, and (for an
// experiment file) its eval section, where the expert controllers take their options from.
struct EnvMaker {
  EnvFactory factory;
  std::string id, type;
  uint64_t seed = 0;
  int num_threads = 1;
  std::optional<Config> eval_section;
};

// N envs stepped by a VecEnv with the Gymnasium 0.29 vector-env conventions. Each reset() and
// step() hands out a fresh NumPy array that the VecEnv writes the observations into.
class PyVecEnv {
 public:
  PyVecEnv(const EnvMaker& maker, int num_envs, int num_threads, std::optional<uint64_t> seed);

  pyb::tuple reset(std::optional<uint64_t> seed);
  pyb::tuple step(const pyb::array_t<float, pyb::array::c_style | pyb::array::forcecast>& actions);
  void close();

  VecEnv& venv();
  const EnvSpec& spec() const { return spec_; }
  const EnvMaker& maker() const { return maker_; }
  int num_envs() const { return num_envs_; }
  // Bumped at every reset of env i (explicit or automatic): controllers with memory restart.
  const std::vector<uint64_t>& episode_ids() const { return episode_id_; }
  // Traffic metrics of each env's episode so far (None for envs that are not traffic networks).
  pyb::list metrics();
  pyb::array_t<double> densities();
  // The base seed of the episodes begun at the last reset (env i: seed + i + k N).
  uint64_t seed() const { return base_seed_; }

 private:
  pyb::array_t<float> fresh_obs();
  pyb::dict final_infos(const std::vector<int>& done);

  EnvMaker maker_;
  int num_envs_;
  std::unique_ptr<VecEnv> venv_;
  EnvSpec spec_;
  std::vector<pyb::ssize_t> obs_shape_;  // (N, observation shape...)
  pyb::array_t<float> obs_;              // the array the VecEnv writes into now
  uint64_t base_seed_ = 0;
  bool started_ = false;
  std::vector<uint64_t> episodes_;   // episodes begun by env i since the last reset
  std::vector<uint64_t> episode_id_;
};

// A TrafficMetrics as the dict of lwrl eval's columns (vht, vmt, speed, delay, ...).
pyb::dict metrics_dict(const TrafficMetrics& m);

void bind_vec_env(pyb::module_& m);
void bind_make(pyb::module_& m);
void bind_controllers(pyb::module_& m);
void bind_policy(pyb::module_& m);
void bind_scenario(pyb::module_& m);

}  // namespace lwrl::py
