// A camera anywhere in a simulated rig's scene, for a person (eyehand view, Python's
// SceneCamera): the robot, the scene's objects and the target LED, drawn at the
// simulator's ground-truth poses of the current tick by a renderer of its own, so that
// looking never changes what the rig's cameras see (nor their noise).
#pragma once

#include "rig/backends/sim/scene_objects.h"
#include "rig/rig.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <vector>

namespace eyehand::rig::simb {

class SceneView {
 public:
  // The scene of `rig` (configured, with ground truth), drawn with `options` (the rig's
  // sim backend's render settings when null: same sky, same ground). Holds `rig` by
  // reference. Throws std::runtime_error for a rig without ground truth, what the
  // Renderer throws, and ConfigError for an object whose file cannot be loaded.
  explicit SceneView(Rig& rig, const render::RenderOptions* options = nullptr);

  // The scene now, seen by `camera` at world_T_optical (optical frame: z forward, x
  // right, y down). Throws std::invalid_argument for an invalid camera, std::runtime_error
  // when the ground truth has no pose for a link or object.
  cv::Mat render(const render::PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical);

  // The robot's link poses of the last render(), model order.
  const std::vector<Eigen::Isometry3d>& robot_link_poses() const { return links_; }
  const model::RobotModel& robot() const { return *robot_; }

 private:
  void refresh();

  Rig& rig_;
  std::shared_ptr<const model::RobotModel> robot_;
  SceneRenderModel scene_;
  std::unique_ptr<render::Renderer> renderer_;
  double target_radius_ = 0.012;
  Eigen::Vector4d target_rgba_{0.1, 0.2, 1.0, 1.0};
  std::vector<Eigen::Isometry3d> links_, objects_, drawn_;
};

}  // namespace eyehand::rig::simb
