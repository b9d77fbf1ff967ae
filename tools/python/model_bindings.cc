// eyehand.Model: a URDF's robot model and its kinematics (eyehand::model).
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "tools/python/bindings.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace eyehand::python {
namespace {

// The model and its kinematics together, as Python sees one robot.
struct PyModel {
  explicit PyModel(const std::string& urdf)
      : model(std::make_shared<const model::RobotModel>(model::load_urdf(urdf))), kinematics(model) {}
  std::shared_ptr<const model::RobotModel> model;
  model::Kinematics kinematics;
};

}  // namespace

void bind_model(py::module_& m) {
  py::class_<PyModel>(m, "Model", "A robot loaded from a URDF, with forward kinematics (SI units, radians)")
      .def(py::init<const std::string&>(), py::arg("urdf"))
      .def_property_readonly("dof", [](const PyModel& p) { return p.kinematics.dof(); })
      .def_property_readonly("lower_limits", [](const PyModel& p) { return p.kinematics.lower_limits(); })
      .def_property_readonly("upper_limits", [](const PyModel& p) { return p.kinematics.upper_limits(); })
      .def("link_index", [](const PyModel& p, const std::string& link) { return p.model->link_index(link); })
      .def(
          "link_pose",
          [](const PyModel& p, const Eigen::VectorXd& q, const std::string& link) {
            return Eigen::Matrix4d(p.kinematics.link_pose(q, p.model->link_index(link)).matrix());
          },
          py::arg("q"), py::arg("link"), "world_T_link (4x4) at joint vector q over the movable joints");
}

}  // namespace eyehand::python
