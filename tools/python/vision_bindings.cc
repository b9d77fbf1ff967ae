// eyehand.detect / triangulate / fixation_step: the vision library on NumPy images.
#include "tools/python/bindings.h"
#include "tools/python/image_array.h"
#include "vision/fixation.h"
#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace eyehand::python {
namespace {

vision::Led led_from_name(const std::string& name) {
  if (name == "red") return vision::Led::kRed;
  if (name == "blue") return vision::Led::kBlue;
  throw std::invalid_argument("led '" + name + "': expected 'red' (hand) or 'blue' (target)");
}

}  // namespace

void bind_vision(py::module_& m) {
  py::class_<vision::StereoGeometry>(m, "StereoCamera", "Parallel stereo intrinsics (px) and baseline (m)")
      .def(py::init([](double fx, std::optional<double> fy, double cx, double cy, double baseline_m, int width, int height) {
             vision::StereoGeometry c;
             c.width = width;
             c.height = height;
             c.fx = fx;
             c.fy = fy.value_or(fx);  // square pixels unless told
             c.cx = cx;
             c.cy = cy;
             c.baseline_m = baseline_m;
             c.validate();
             return c;
           }),
           py::arg("fx") = kDefaultFocalPx, py::arg("fy") = std::nullopt, py::arg("cx") = 319.5, py::arg("cy") = 239.5,
           py::arg("baseline_m") = 0.12, py::arg("width") = 640, py::arg("height") = 480)
      .def_readonly("width", &vision::StereoGeometry::width)
      .def_readonly("height", &vision::StereoGeometry::height)
      .def_readonly("fx", &vision::StereoGeometry::fx)
      .def_readonly("fy", &vision::StereoGeometry::fy)
      .def_readonly("cx", &vision::StereoGeometry::cx)
      .def_readonly("cy", &vision::StereoGeometry::cy)
      .def_readonly("baseline_m", &vision::StereoGeometry::baseline_m);

  m.def(
      "detect",
      [](const py::array& image, const std::string& led) -> std::optional<Eigen::Vector2d> {
        const vision::LedDetector detector;
        const auto obs = detector.detect(array_to_mat(image, "detect: image"), led_from_name(led));
        if (!obs.seen) return std::nullopt;
        return obs.pixel;
      },
      py::arg("image"), py::arg("led") = "red",
      "Sub-pixel centre (u, v) of the red or blue LED in a BGR image (full-frame search), or None");

  m.def(
      "triangulate",
      [](const vision::StereoGeometry& camera, const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px) {
        const auto p = vision::triangulate(camera, left_px, right_px);
        if (!p.valid()) {
          throw std::invalid_argument(std::string("triangulate: ") + vision::to_string(p.status) +
                                      " (disparity " + std::to_string(p.disparity_px) + " px)");
        }
        return p.position_m;
      },
      py::arg("camera"), py::arg("left_px"), py::arg("right_px"),
      "Point (m) in the cyclopean optical frame (x right, y down, z forward)");

  m.def(
      "fixation_step",
      [](const vision::StereoGeometry& camera, const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
         double gain, double max_step_rad) {
        vision::FixationConfig config;
        config.gain = gain;
        config.max_step_rad = max_step_rad;
        const vision::FixationController controller(config);
        const auto c = controller.correction(vision::triangulate(camera, left_px, right_px));
        py::dict d;
        d["valid"] = c.valid;
        d["d_pan"] = c.d_pan_rad;
        d["d_tilt"] = c.d_tilt_rad;
        d["error_px"] = c.error_px;
        d["fixated"] = c.fixated;
        return d;
      },
      py::arg("camera"), py::arg("left_px"), py::arg("right_px"), py::arg("gain") = 1.0,
      py::arg("max_step_rad") = 0.2, "Pan and tilt corrections (rad) that fixate the point");
}

}  // namespace eyehand::python
