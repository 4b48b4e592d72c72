// lwrl.make's C++ half: an experiment file (with --set overrides, validated as `lwrl train` and
// `lwrl eval` do) or an env section given as YAML text, turned into an env factory.

#include "bindings.hpp"
#include "envs/registry.hpp"
#include "experiments/experiment.hpp"

namespace lwrl::py {

namespace {
// The whole file is loaded and checked as the lwrl command does, so a bad file raises the
// message the command prints. `eval_env`: the evaluation env (eval.env_set applied).
EnvMaker from_experiment(const std::string& path, const std::vector<std::string>& overrides,
                         bool eval_env) {
  pyb::gil_scoped_release released;
  const Experiment x = Experiment::load(path, overrides);
  EnvMaker m;
  m.factory = eval_env ? x.eval_env_factory : x.env_factory;
  m.id = path;
  m.type = x.env_type;
  m.seed = eval_env ? x.eval.seed : x.seed;
  m.num_threads = x.train.env_threads;
  m.eval_section = x.eval.section;
  return m;
}

// `text` is a document with one `env:` section (written by lwrl.make from its keyword
// settings); unknown keys are errors, relative paths are taken from the working directory.
EnvMaker from_settings(const std::string& text, const std::string& name) {
  pyb::gil_scoped_release released;
  const Config c = Config::from_string(text, name);
  const Config env = c.section("env");
  EnvMaker m;
  m.factory = make_env_factory(env, ".");
  c.finish();
  m.id = name;
  m.type = c.resolved()["env"]["type"].as<std::string>();
  return m;
}
}  // namespace

void bind_make(pyb::module_& m) {
  using namespace pybind11::literals;
  pyb::class_<EnvMaker>(m, "EnvMaker")
      .def_readonly("id", &EnvMaker::id)
      .def_readonly("type", &EnvMaker::type)
      .def_readonly("seed", &EnvMaker::seed)
      .def_readonly("num_threads", &EnvMaker::num_threads);
  m.def("maker_from_experiment", &from_experiment, "path"_a, "overrides"_a, "eval_env"_a);
  m.def("maker_from_settings", &from_settings, "text"_a, "name"_a);
  m.def("env_types", &env_types, "The env types this build knows");
}

}  // namespace lwrl::py
