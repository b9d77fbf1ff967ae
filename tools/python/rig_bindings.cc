// eyehand.Rig: a rig description, URDF or recording opened through rig::open_rig, driven
// tick by tick from Python. Non-ok statuses raise eyehand.StatusError with their text.
#include "rig/load.h"
#include "rig/rig.h"
#include "tools/python/bindings.h"
#include "tools/python/image_array.h"
#include "tools/protocols/camera_geometry.h"
#include "vision/stereo_geometry.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace eyehand::python {
namespace {

py::dict stamp_dict(const rig::SampleStamp& s) {
  py::dict d;
  d["time_ns"] = s.time_ns;
  d["seconds"] = s.seconds();
  d["sequence"] = s.sequence;
  d["domain"] = rig::clock_domain_name(s.domain);
  return d;
}

rig::TargetPlacer& placer(rig::Rig& r) {
  if (!r.target_placer()) throw std::runtime_error("this rig has no target placer (only simulated rigs do)");
  return *r.target_placer();
}

rig::GroundTruth& truth(rig::Rig& r) {
  if (!r.ground_truth()) throw std::runtime_error("this rig has no ground truth (only simulated rigs do)");
  return *r.ground_truth();
}

std::unique_ptr<rig::Rig> open(const std::string& path, std::optional<std::uint64_t> seed) {
  return seed ? rig::open_rig(path, *seed) : rig::open_rig(path);
}

}  // namespace

void bind_rig(py::module_& m) {
  py::class_<rig::Rig>(m, "Rig", "A rig (YAML description, bare URDF or recording folder), configured on open")
      .def(py::init(&open), py::arg("path"), py::arg("seed") = py::none(),
           "Opens and configures the rig; `seed` replaces the description's seed")
      .def("activate", &rig::Rig::activate, "Every joint group holds its measured position")
      .def("deactivate", &rig::Rig::deactivate)
      .def("step", [](rig::Rig& r) { throw_if_error(r.step()); }, "One control tick (simulated: tick_seconds of physics)")
      .def_property_readonly("tick", &rig::Rig::tick)
      .def_property_readonly("tick_seconds", &rig::Rig::tick_seconds)
      .def_property_readonly("joint_groups", &rig::Rig::joint_group_names)
      .def("joint_names", [](rig::Rig& r, const std::string& g) { return r.joint_group(g).spec().names(); })
      .def(
          "read",
          [](rig::Rig& r, const std::string& group) {
            rig::JointGroupState s;
            throw_if_error(r.joint_group(group).read(s));
            py::dict d;
            d["position"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(s.position.data(), Eigen::Index(s.position.size())));
            d["velocity"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(s.velocity.data(), Eigen::Index(s.velocity.size())));
            d["effort"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(s.effort.data(), Eigen::Index(s.effort.size())));
            d["stamp"] = stamp_dict(s.stamp);
            return d;
          },
          py::arg("group"), "Joint state: position (rad or m), velocity, effort, stamp")
      .def(
          "write",
          [](rig::Rig& r, const std::string& group, const std::vector<double>& targets) {
            throw_if_error(r.write(group, rig::JointCommand::position(targets)));
          },
          py::arg("group"), py::arg("positions"), "Position targets (rad or m), clamped to the limits")
      .def(
          "stereo",
          [](rig::Rig& r) {
            rig::StereoFrame f;
            throw_if_error(r.stereo().read(f));
            return py::make_tuple(mat_to_array(f.left), mat_to_array(f.right), stamp_dict(f.stamp));
          },
          "(left, right, stamp): both eyes as HxWx3 uint8 BGR arrays over the rig's images (no copy)")
      .def("camera_names", &rig::Rig::camera_names, "The rig's mono cameras (kind camera), in file order")
      .def(
          "camera",
          [](rig::Rig& r, const std::string& name) {
            rig::CameraFrame f;
            throw_if_error(r.camera(name).read(f));
            return py::make_tuple(mat_to_array(f.image), stamp_dict(f.stamp));
          },
          py::arg("name"), "(image, stamp): a mono camera's frame as an HxWx3 uint8 BGR array over the rig's image (no copy)")
      .def(
          "stereo_camera",
          [](rig::Rig& r) {
            return protocols::stereo_geometry(r.stereo().spec());
          },
          "The stereo camera's intrinsics for eyehand.triangulate / fixation_step")
      .def(
          "place_target", [](rig::Rig& r, const Eigen::Vector3d& p) { throw_if_error(placer(r).place(p)); },
          py::arg("position"), "Shows the blue target LED at a world position (m)")
      .def("hide_target", [](rig::Rig& r) { throw_if_error(placer(r).hide()); })
      .def("link_names", [](rig::Rig& r) { return truth(r).link_names(); })
      .def(
          "link_pose",
          [](rig::Rig& r, const std::string& link) {
            Eigen::Isometry3d pose;
            throw_if_error(truth(r).link_pose(link, pose));
            return Eigen::Matrix4d(pose.matrix());
          },
          py::arg("link"), "Ground truth world_T_link (4x4, m) of a link, e.g. 'hand_led'")
      .def(
          "link_position",
          [](rig::Rig& r, const std::string& link) {
            Eigen::Vector3d p;
            throw_if_error(truth(r).link_position(link, p));
            return p;
          },
          py::arg("link"));
}

}  // namespace eyehand::python
