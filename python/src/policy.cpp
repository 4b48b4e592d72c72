// An exported TorchScript policy (lwrl export's policy.pt) acting on a vector env: one batched
// forward of the [N, obs...] observations, the deterministic actions in the env's units.
#include "agents/policies/export.hpp"
#include "bindings.hpp"

namespace lwrl::py {

namespace {
class PyPolicy {
 public:
  PyPolicy(const std::string& path, pyb::object env)
      : spec_(env.cast<PyVecEnv&>().spec()), controller_(path, spec_, path) {}

  pyb::array_t<float> act(const pyb::array_t<float, pyb::array::c_style | pyb::array::forcecast>& obs) {
    const int64_t o = static_cast<int64_t>(spec_.obs_size());
    if (obs.ndim() < 1 || obs.shape(0) < 1 || obs.size() != obs.shape(0) * o)
      throw InputError("obs: expected [batch, " + spec_.observation.describe() +
                       "] observations, got " + std::to_string(obs.size()) + " values");
    const int64_t batch = obs.shape(0);
    std::vector<int64_t> in_shape{batch};
    for (int64_t d : spec_.observation.shape) in_shape.push_back(d);
    std::vector<pyb::ssize_t> out_shape{static_cast<pyb::ssize_t>(batch)};
    for (int64_t d : spec_.action.shape) out_shape.push_back(static_cast<pyb::ssize_t>(d));
    pyb::array_t<float> actions(out_shape);
    {
      pyb::gil_scoped_release released;
      torch::NoGradGuard no_grad;
      const torch::Tensor in = torch::from_blob(const_cast<float*>(obs.data()), in_shape);
      const torch::Tensor a = controller_.forward(in).to(torch::kFloat32).contiguous();
      if (a.numel() != actions.size())
        throw InputError("policy: expected " + std::to_string(actions.size()) +
                         " actions, got " + std::to_string(a.numel()));
      std::copy(a.data_ptr<float>(), a.data_ptr<float>() + a.numel(), actions.mutable_data());
    }
    return actions;
  }

 private:
  EnvSpec spec_;
  TorchScriptController controller_;
};
}  // namespace

void bind_policy(pyb::module_& m) {
  using namespace pybind11::literals;
  pyb::class_<PyPolicy>(m, "Policy")
      .def(pyb::init<const std::string&, pyb::object>(), "path"_a, "env"_a)
      .def("__call__", &PyPolicy::act, "obs"_a);
}

}  // namespace lwrl::py
