// eyehand's error types as Python exceptions.
#include "learner/invariant.h"
#include "rig/params.h"
#include "tools/python/bindings.h"

namespace py = pybind11;

namespace eyehand::python {
namespace {

// A rig status that is not ok, thrown through pybind11 as eyehand.StatusError.
struct StatusException : std::runtime_error {
  explicit StatusException(const rig::Status& s) : std::runtime_error(s.to_string()) {}
};

}  // namespace

void throw_if_error(const rig::Status& status) {
  if (!status) throw StatusException(status);
}

void bind_status_errors(py::module_& m) {
  py::register_exception<StatusException>(m, "StatusError", PyExc_RuntimeError);
  py::register_exception<rig::ConfigError>(m, "ConfigError", PyExc_RuntimeError);
  // A bug in the learner: the interpreter lives on and the caller sees where it broke.
  py::register_exception<learner::InvariantViolation>(m, "InvariantError", PyExc_RuntimeError);
}

}  // namespace eyehand::python
