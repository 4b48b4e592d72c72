// lwrl.VectorEnv's C++ half: reset / step with Gymnasium 0.29's vector-env semantics on a VecEnv
// (its thread pool, the GIL released while stepping).
#include <algorithm>
#include <stdexcept>

#include "bindings.hpp"
#include "experiments/evaluation.hpp"

namespace lwrl::py {

using namespace pybind11::literals;

namespace {
std::string shape_text(const pyb::array& a) {
  std::string s = "(";
  for (pyb::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}
}  // namespace

pyb::dict metrics_dict(const TrafficMetrics& m) {
  pyb::dict d;
  d["vht"] = m.vht();
  d["vmt"] = m.vmt;
  d["speed"] = m.avg_speed_mph();
  d["delay"] = m.delay;
  d["vht_mainline"] = m.vht_mainline;
  d["vht_queue"] = m.vht_queue;
  d["duration_h"] = m.duration_h;
  d["vehicles_mainline"] = m.vehicles_mainline;
  d["vehicles_queue"] = m.vehicles_queue;
  d["vehicles_out"] = m.vehicles_out;
  return d;
}

PyVecEnv::PyVecEnv(const EnvMaker& maker, int num_envs, int num_threads,
                   std::optional<uint64_t> seed)
    : maker_(maker), num_envs_(num_envs) {
  if (num_envs < 1)
    throw InputError("num_envs: expected a positive integer, got " + std::to_string(num_envs));
  if (num_threads < 1)
    throw InputError("num_threads: expected a positive integer, got " +
                     std::to_string(num_threads));
  {
    pyb::gil_scoped_release released;
    venv_ = std::make_unique<VecEnv>(maker.factory, num_envs, num_threads);
  }
  spec_ = venv_->spec();
  obs_shape_.push_back(num_envs);
  for (int64_t d : spec_.observation.shape) obs_shape_.push_back(static_cast<pyb::ssize_t>(d));
  base_seed_ = seed ? *seed : maker.seed;
  episodes_.assign(num_envs, 0);
  episode_id_.assign(num_envs, 0);
}

VecEnv& PyVecEnv::venv() {
  if (!venv_) throw std::runtime_error("the env is closed");
  return *venv_;
}

pyb::array_t<float> PyVecEnv::fresh_obs() {
  pyb::array_t<float> a(obs_shape_);
  venv().set_obs_buffer({a.mutable_data(), static_cast<std::size_t>(a.size())});
  obs_ = a;
  return a;
}

pyb::tuple PyVecEnv::reset(std::optional<uint64_t> seed) {
  if (seed) {
    base_seed_ = *seed;
  } else if (started_) {
    // No seed: every env begins an episode with a seed none of its earlier episodes had,
    // continuing the sequence seed + i + k N past the most episodes any env has begun.
    const uint64_t most = *std::max_element(episodes_.begin(), episodes_.end());
    base_seed_ += most * static_cast<uint64_t>(num_envs_);
  }
  pyb::array_t<float> obs = fresh_obs();
  {
    pyb::gil_scoped_release released;
    venv_->reset(base_seed_);
  }
  started_ = true;
  std::fill(episodes_.begin(), episodes_.end(), 1);
  for (auto& id : episode_id_) ++id;
  return pyb::make_tuple(obs, pyb::dict());
}

pyb::tuple PyVecEnv::step(
    const pyb::array_t<float, pyb::array::c_style | pyb::array::forcecast>& actions) {
  VecEnv& v = venv();
  if (!started_) throw InputError("step() before reset(): call reset() first");
  const std::size_t act = spec_.act_size();
  if (actions.ndim() < 1 || actions.shape(0) != num_envs_ ||
      static_cast<std::size_t>(actions.size()) != num_envs_ * act) {
    std::string want = "(" + std::to_string(num_envs_);
    for (int64_t d : spec_.action.shape) want += ", " + std::to_string(d);
    throw InputError("actions: expected an array of shape " + want + "), got shape " +
                     shape_text(actions));
  }
  // Checked before any env steps, so that a bad action leaves every env as it was.
  for (int i = 0; i < num_envs_; ++i)
    spec_.action.check_finite({actions.data() + i * act, act},
                              "actions[" + std::to_string(i) + "]");
  pyb::array_t<float> obs = fresh_obs();
  {
    pyb::gil_scoped_release released;
    v.step({actions.data(), static_cast<std::size_t>(actions.size())});
  }
  pyb::array_t<double> rewards(num_envs_);
  pyb::array_t<bool> terminated(num_envs_), truncated(num_envs_);
  auto r = rewards.mutable_unchecked<1>();
  auto te = terminated.mutable_unchecked<1>();
  auto tr = truncated.mutable_unchecked<1>();
  std::vector<int> done;
  for (int i = 0; i < num_envs_; ++i) {
    r(i) = v.rewards()[i];
    te(i) = v.terminated()[i] != 0;
    tr(i) = v.truncated()[i] != 0;
    if (te(i) || tr(i)) {
      done.push_back(i);
      ++episodes_[i];
      ++episode_id_[i];
    }
  }
  pyb::dict info = done.empty() ? pyb::dict() : final_infos(done);
  return pyb::make_tuple(obs, rewards, terminated, truncated, info);
}

// Gymnasium 0.29 (SyncVectorEnv): info["final_observation"] and info["final_info"] are object
// arrays, None except at the envs that finished, with the masks "_final_observation" and
// "_final_info". Each final info holds "episode" {"r": return, "l": length} (as Gymnasium's
// RecordEpisodeStatistics) and, for traffic envs, the episode's metrics.
pyb::dict PyVecEnv::final_infos(const std::vector<int>& done) {
  pyb::module_ np = pyb::module_::import("numpy");
  pyb::object none = pyb::none();
  pyb::object final_obs = np.attr("full")(num_envs_, none, "dtype"_a = "O");
  pyb::object final_info = np.attr("full")(num_envs_, none, "dtype"_a = "O");
  pyb::array_t<bool> mask(num_envs_);
  std::fill(mask.mutable_data(), mask.mutable_data() + num_envs_, false);
  const std::vector<pyb::ssize_t> single(obs_shape_.begin() + 1, obs_shape_.end());
  for (int i : done) {
    pyb::array_t<float> o(single);
    const span<const float> f = venv_->final_obs(i);
    std::copy(f.begin(), f.end(), o.mutable_data());
    pyb::dict episode;
    episode["r"] = venv_->finished_return(i);
    episode["l"] = venv_->finished_length(i);
    pyb::dict d;
    d["episode"] = episode;
    const TrafficMetrics& m = venv_->finished_metrics(i);
    if (m.valid) d.attr("update")(metrics_dict(m));
    final_obs[pyb::int_(i)] = o;
    final_info[pyb::int_(i)] = d;
    mask.mutable_data()[i] = true;
  }
  pyb::dict info;
  info["final_observation"] = final_obs;
  info["_final_observation"] = mask;
  info["final_info"] = final_info;
  info["_final_info"] = np.attr("array")(mask);
  return info;
}

pyb::list PyVecEnv::metrics() {
  pyb::list out;
  for (int i = 0; i < num_envs_; ++i) {
    const TrafficMetrics m = venv().env(i).metrics();
    out.append(m.valid ? pyb::object(metrics_dict(m)) : pyb::none());
  }
  return out;
}

pyb::array_t<double> PyVecEnv::densities() {
  const std::size_t cells = venv().env(0).densities().size();
  pyb::array_t<double> a({static_cast<pyb::ssize_t>(num_envs_), static_cast<pyb::ssize_t>(cells)});
  for (int i = 0; i < num_envs_; ++i) {
    const span<const double> d = venv_->env(i).densities();
    std::copy(d.begin(), d.end(), a.mutable_data() + i * cells);
  }
  return a;
}

void PyVecEnv::close() {
  pyb::gil_scoped_release released;
  venv_.reset();
}

namespace {
pyb::dict box_dict(const Box& b) {
  pyb::dict d;
  pyb::tuple shape(b.shape.size());
  for (std::size_t i = 0; i < b.shape.size(); ++i) shape[i] = b.shape[i];
  std::vector<pyb::ssize_t> s(b.shape.begin(), b.shape.end());
  pyb::array_t<float> low(s), high(s);
  std::copy(b.low.begin(), b.low.end(), low.mutable_data());
  std::copy(b.high.begin(), b.high.end(), high.mutable_data());
  d["shape"] = shape;
  d["low"] = low;
  d["high"] = high;
  return d;
}
}  // namespace

void bind_vec_env(pyb::module_& m) {
  pyb::class_<PyVecEnv>(m, "VecEnv", pyb::dynamic_attr())
      .def(pyb::init<const EnvMaker&, int, int, std::optional<uint64_t>>(), "maker"_a,
           "num_envs"_a, "num_threads"_a, "seed"_a = pyb::none())
      .def("reset", &PyVecEnv::reset, "seed"_a = pyb::none(),
           "Begins an episode in every env; returns (obs, info)")
      .def("step", &PyVecEnv::step, "actions"_a,
           "Steps every env; returns (obs, rewards, terminated, truncated, info)")
      .def("close", &PyVecEnv::close)
      .def("metrics", &PyVecEnv::metrics, "Traffic metrics of each env's episode so far")
      .def("densities", &PyVecEnv::densities, "Density of every cell of each env (veh/mi/lane)")
      .def_property_readonly("num_envs", &PyVecEnv::num_envs)
      .def_property_readonly("seed", &PyVecEnv::seed)
      .def_property_readonly("_observation_box",
                             [](const PyVecEnv& e) { return box_dict(e.spec().observation); })
      .def_property_readonly("_action_box",
                             [](const PyVecEnv& e) { return box_dict(e.spec().action); })
      .def_property_readonly("env_type", [](const PyVecEnv& e) { return e.maker().type; })
      .def_property_readonly("spec_name", [](const PyVecEnv& e) { return e.spec().name; })
      .def_property_readonly("horizon", [](const PyVecEnv& e) { return e.spec().horizon; })
      .def_property_readonly("decision_dt_s",
                             [](const PyVecEnv& e) { return e.spec().decision_dt_s; })
      .def_property_readonly("controlled_cells",
                             [](const PyVecEnv& e) { return e.spec().controlled_cells; });
  m.def(
      "interval95",
      [](const std::vector<double>& x) {
        const Interval i = interval95(x);
        return pyb::make_tuple(i.mean, i.half_width);
      },
      "x"_a, "Mean and half-width of the 95 % t-interval, as lwrl eval reports them");
}

}  // namespace lwrl::py
