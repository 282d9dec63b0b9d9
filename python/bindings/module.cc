// `volohm._volohm`: the C++ side of the Python module. volohm's input errors
// (core::InputError) reach Python as ValueError with volohm's message.
#include <pybind11/pybind11.h>

#include "core/check.h"
#include "python/bindings/bindings.h"

PYBIND11_MODULE(_volohm, m) {
  m.doc() = "volohm's C++ core; use the `volohm` package, not this module";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const volohm::core::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  volohm::python::BindFrozenLake(m);
  volohm::python::BindRules(m);
  volohm::python::BindNavigation(m);
  volohm::python::BindExperiments(m);
}
