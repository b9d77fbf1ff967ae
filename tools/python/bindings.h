// One registration function per library bound into the `eyehand` Python module.
#pragma once

#include "rig/status.h"

#include <pybind11/pybind11.h>

namespace eyehand::python {

void bind_status_errors(pybind11::module_& m);
void bind_model(pybind11::module_& m);
void bind_rig(pybind11::module_& m);
void bind_vision(pybind11::module_& m);
void bind_learner(pybind11::module_& m);

// Raises eyehand.StatusError carrying the status text ("device_error: ...") unless ok.
void throw_if_error(const rig::Status& status);

}  // namespace eyehand::python
