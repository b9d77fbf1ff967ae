// Small hand-built RobotModels and camera poses for the renderer's tests.
#pragma once

#include "sim/render/camera.h"
#include "model/robot_model.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace eyehand::render::testing {

inline model::Visual sphere_visual(double radius, const Eigen::Vector4d& rgba, const std::string& material) {
  model::Visual v;
  v.geometry.kind = model::Geometry::Kind::kSphere;
  v.geometry.radius = radius;
  v.material = model::Material{material, rgba, material.rfind("led", 0) == 0};
  return v;
}

inline model::Visual box_visual(const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                              const Eigen::Vector4d& rgba) {
  model::Visual v;
  v.geometry.kind = model::Geometry::Kind::kBox;
  v.geometry.box_size = size;
  v.origin.translation() = centre;
  v.material = model::Material{"paint", rgba, false};
  return v;
}

inline model::Visual cylinder_visual(double radius, double length, const Eigen::Vector3d& centre,
                                   const Eigen::Vector4d& rgba) {
  model::Visual v;
  v.geometry.kind = model::Geometry::Kind::kCylinder;
  v.geometry.radius = radius;
  v.geometry.length = length;
  v.origin.translation() = centre;
  v.material = model::Material{"paint", rgba, false};
  return v;
}

// A model of `links` links in a chain of fixed joints (poses come from the test anyway).
inline model::RobotModel model_with_links(std::vector<model::Link> links) {
  model::RobotModel m;
  m.name = "test_model";
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name.empty()) links[i].name = "link_" + std::to_string(i);
    if (i > 0) {
      model::Joint j;
      j.name = "joint_" + std::to_string(i);
      j.parent_link = static_cast<int>(i - 1);
      j.child_link = static_cast<int>(i);
      links[i].parent_joint = static_cast<int>(m.joints.size());
      links[i - 1].child_joints.push_back(static_cast<int>(m.joints.size()));
      m.joints.push_back(j);
    }
  }
  m.links = std::move(links);
  return m;
}

// A little table scene: a table top, a post, a red LED (link 1) and a blue box.
inline model::RobotModel table_scene() {
  model::Link base;
  base.visuals.push_back(box_visual({1.2, 0.8, 0.04}, {0, 0, 0.73}, {0.62, 0.46, 0.3, 1}));
  base.visuals.push_back(cylinder_visual(0.03, 0.7, {-0.3, 0.2, 1.1}, {0.2, 0.38, 0.7, 1}));
  base.visuals.push_back(box_visual({0.1, 0.1, 0.1}, {0.2, -0.2, 0.8}, {0.1, 0.2, 0.9, 1}));
  model::Link led;
  led.visuals.push_back(sphere_visual(0.012, {1, 0, 0, 1}, "led_red"));
  return model_with_links({base, led});
}

// world_T_optical of a camera at `eye` looking at `target` with world z up
// (optical frame: z forward, x right, y down).
inline Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                 const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ()) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

// 64-bit FNV-1a over an image's pixel bytes, row by row.
template <typename MatT>
std::uint64_t image_hash(const MatT& image) {
  std::uint64_t h = 1469598103934665603ull;
  const std::size_t row_bytes = image.cols * image.elemSize();
  for (int r = 0; r < image.rows; ++r) {
    const auto* p = image.template ptr<unsigned char>(r);
    for (std::size_t i = 0; i < row_bytes; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  return h;
}

}  // namespace eyehand::render::testing
