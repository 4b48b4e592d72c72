// The extension module lwrl._lwrl; the package lwrl (python/lwrl) builds its Python API on it.
// lwrl's InputError (bad input: the lwrl command's exit code 2) becomes ValueError with the
// message the command prints after "error: ".
#include <c10/util/Exception.h>

#include "bindings.hpp"
#include "core/error.hpp"

PYBIND11_MODULE(_lwrl, m) {
  namespace pyb = pybind11;
  m.doc() = "lwrl: LWR / CTM traffic simulators as vector environments";
  pyb::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const lwrl::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const c10::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what_without_backtrace());
    }
  });
  lwrl::py::bind_make(m);
  lwrl::py::bind_vec_env(m);
  lwrl::py::bind_controllers(m);
  lwrl::py::bind_policy(m);
  lwrl::py::bind_scenario(m);
}
