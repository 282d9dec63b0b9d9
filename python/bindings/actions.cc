#include <string>

#include "core/check.h"
#include "python/bindings/bindings.h"

namespace volohm::python {

namespace py = pybind11;

py::array_t<int64_t> IntegerActions(const py::array& actions, int n) {
  VOLOHM_THROW_UNLESS(
      actions.dtype().kind() == 'i' || actions.dtype().kind() == 'u',
      "actions must be integers, got an array of dtype "
          << std::string(py::str(actions.dtype())));
  VOLOHM_THROW_UNLESS(actions.ndim() == 1 && actions.shape(0) == n,
                      "actions must have shape (" << n << ",)");
  return py::array_t<int64_t, py::array::c_style |
                                  py::array::forcecast>::ensure(actions);
}

}  // namespace volohm::python
