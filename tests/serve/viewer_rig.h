// The rig the viewer's tests serve: eyehand's own robot in the simulator with a small
// stereo pair (320 x 240, the default rig's field of view) and one mono camera beside the
// arm, so that a tick renders quickly.
#pragma once

#include "tests/assets.h"

#include "model/mesh.h"
#include "rig/rig.h"
#include "rig/rig_config.h"
#include "tools/serve/viewer_scene.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace eyehand::serve::testing {

inline std::string viewer_rig_yaml(const std::string& extra = "") {
  return "name: viewer_test\n"
         "seed: 1\n"
         "model: \"" + test::kRigUrdf + "\"\n"
         "fixed_joints:\n"
         "  head_post_joint: {xyz: [1.0, 1.8, 0.05], rpy: [0, 0, -1.7736]}\n"
         "home: {arm_joint_5: 0.0}\n" + extra +
         "backends:\n"
         "  sim: {physics: {substeps: 10}, render: {noise_stddev: 0.0, msaa_samples: 0}}\n"
         "components:\n"
         "  arm: {backend: sim, joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]}\n"
         "  head: {backend: sim, joints: [head_pan_joint, head_tilt_joint]}\n"
         "  gripper: {backend: sim, joints: [gripper_finger_left_joint, gripper_finger_right_joint]}\n"
         "  stereo: {backend: sim, left_frame: camera_left_optical_frame, right_frame: camera_right_optical_frame,\n"
         "           width: 320, height: 240, fx: 343.1, fy: 343.1, cx: 159.5, cy: 119.5}\n"
         "  scene: {backend: sim, kind: camera, width: 320, height: 240, fx: 240, fy: 240, cx: 159.5, cy: 119.5,\n"
         "          mount: {link: world, xyz: [2.6, -1.6, 1.7], look_at: [0.6, 0.0, 1.0]}}\n";
}

inline std::unique_ptr<rig::Rig> viewer_rig(const std::string& extra = "") {
  return std::make_unique<rig::Rig>(
      rig::parse_rig_config(viewer_rig_yaml(extra), "viewer_test.yaml", std::filesystem::current_path()));
}

// A textured board as a scene object: a square of `side` m in its z = 0 plane, texture
// coordinates (0, 0) at its (-x, -y) corner, whose image holds four quadrants (row 0 at
// the top): red top left, green top right, blue bottom left, white bottom right. So on
// the board, (-x, +y) is red, (+x, +y) green, (-x, -y) blue and (+x, -y) white.
inline ViewerObject textured_board(const std::filesystem::path& dir, double side, const Eigen::Isometry3d& pose) {
  std::filesystem::create_directories(dir);
  cv::Mat bgr(64, 64, CV_8UC3);
  bgr(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(0, 0, 255));
  bgr(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));
  bgr(cv::Rect(0, 32, 32, 32)).setTo(cv::Scalar(255, 0, 0));
  bgr(cv::Rect(32, 32, 32, 32)).setTo(cv::Scalar(255, 255, 255));
  if (!cv::imwrite((dir / "quadrants.png").string(), bgr)) throw std::runtime_error("cannot write quadrants.png");
  std::ofstream(dir / "board.mtl") << "newmtl board\nKd 1 1 1\nmap_Kd quadrants.png\n";
  std::ofstream(dir / "board.obj") << "mtllib board.mtl\n"
                                      "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                      "usemtl board\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  ViewerObject board;
  board.name = "board";
  board.visuals.resize(1);
  model::Geometry& g = board.visuals[0].geometry;
  g.kind = model::Geometry::Kind::kMesh;
  g.mesh_file = dir / "board.obj";
  g.mesh = model::load_mesh(g.mesh_file);
  g.mesh_scale = Eigen::Vector3d::Constant(side);
  board.pose = pose;
  return board;
}

}  // namespace eyehand::serve::testing
