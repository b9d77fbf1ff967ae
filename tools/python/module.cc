// The `eyehand` Python module. C++ exceptions become Python exceptions with the same
// message: std::invalid_argument -> ValueError, std::out_of_range -> IndexError,
// std::runtime_error (file and config errors) -> RuntimeError, eyehand.ConfigError for a
// bad rig description, eyehand.StatusError for a rig call that did not succeed.
#include "tools/python/bindings.h"

PYBIND11_MODULE(eyehand, m) {
  m.doc() = "eyehand: simulated hand-eye rig, vision and learners on NumPy arrays";
  m.attr("__version__") = EYEHAND_VERSION;
  eyehand::python::bind_status_errors(m);
  eyehand::python::bind_model(m);
  eyehand::python::bind_rig(m);
  eyehand::python::bind_vision(m);
  eyehand::python::bind_learner(m);
}
