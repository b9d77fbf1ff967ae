// eyehand.Rig: a rig description, URDF or recording opened through rig::open_rig, driven
// tick by tick from Python. Non-ok statuses raise eyehand.StatusError with their text.
#include "rig/backends/sim/scene_view.h"
#include "rig/load.h"
#include "rig/rig.h"
#include "sim/render/camera.h"
#include "tools/python/bindings.h"
#include "tools/python/image_array.h"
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

// A 4x4 world_T_optical as an isometry; ValueError (std::invalid_argument) when it is
// not a rigid transform.
Eigen::Isometry3d rigid_pose(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if (!m.allFinite() || !(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || r.determinant() < 0 ||
      !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw std::invalid_argument("pose: expected a rigid 4x4 transform (rotation and translation, last row 0 0 0 1)");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = m.topRightCorner<3, 1>();
  return t;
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
            return r.stereo().spec();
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

  py::class_<rig::simb::SceneView>(m, "SceneCamera",
                                   "A camera anywhere in a simulated rig's scene (robot, objects, target LED), "
                                   "drawn at the ground truth of the current tick; the rig's own cameras are not disturbed")
      .def(py::init([](rig::Rig& r) { return std::make_unique<rig::simb::SceneView>(r); }), py::arg("rig"),
           py::keep_alive<1, 2>())
      .def(
          "render",
          [](rig::simb::SceneView& v, const Eigen::Matrix4d& pose, int width, int height, double hfov_deg,
             std::optional<double> fx, std::optional<double> fy, std::optional<double> cx, std::optional<double> cy) {
            if (!(hfov_deg > 0 && hfov_deg < 180)) throw std::invalid_argument("hfov_deg: must be in (0, 180)");
            render::PinholeCamera camera = render::PinholeCamera::from_hfov(width, height, hfov_deg * M_PI / 180.0);
            camera.far_m = 50.0;
            if (fx) camera.fx = *fx;
            camera.fy = fy ? *fy : camera.fx;
            if (cx) camera.cx = *cx;
            if (cy) camera.cy = *cy;
            return mat_to_array(v.render(camera, rigid_pose(pose)));
          },
          py::arg("world_T_camera"), py::arg("width") = 640, py::arg("height") = 480, py::arg("hfov_deg") = 60.0,
          py::arg("fx") = py::none(), py::arg("fy") = py::none(), py::arg("cx") = py::none(), py::arg("cy") = py::none(),
          "HxWx3 uint8 BGR image of a pinhole camera at world_T_camera (4x4, optical frame: z forward, x right, y down; "
          "eyehand.look_at makes one); intrinsics from hfov_deg unless fx (fy = fx), cx, cy are given, in pixels");
  m.def(
      "look_at",
      [](const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
        return Eigen::Matrix4d(render::optical_look_at(eye, target, up).matrix());
      },
      py::arg("eye"), py::arg("target"), py::arg("up") = Eigen::Vector3d(0, 0, 1),
      "world_T_optical (4x4) of a camera at `eye` looking at `target`, the image's up toward `up` (world +z)");
}

}  // namespace eyehand::python
