// Off-screen renderer of a model::RobotModel: colour, depth and synchronised stereo
// images from pinhole cameras (camera.h), through a headless EGL OpenGL 3.3 context.
//
// Construction uploads every link's visual geometry once; each frame only passes the
// link poses. Images are OpenCV-convention: top row first; colour CV_8UC3 BGR.
// A Renderer is used from one thread at a time; several may exist in one process
// (they share the process's EGL context, each makes it current before drawing).
#pragma once

#include "sim/render/camera.h"
#include "sim/render/render_options.h"
#include "model/robot_model.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace eyehand::render {

class EglContext;

// Both eyes of one stereo frame, drawn from the same link poses (the same instant).
struct StereoImages {
  cv::Mat left;   // CV_8UC3 BGR
  cv::Mat right;  // CV_8UC3 BGR
};

// Parts of each eye's image to draw (px, image coordinates), as a camera's areas of
// interest. An empty rectangle means the whole image.
struct StereoRegions {
  cv::Rect left;
  cv::Rect right;
};

class Renderer {
 public:
  // Uploads the model's visuals (meshes as loaded in the model, primitives tessellated)
  // and the ground. The model is not referenced afterwards. Throws
  // std::invalid_argument for invalid options or visuals (naming the link), and
  // std::runtime_error when no headless OpenGL context can be created or the GPU
  // pipeline does not produce pixels.
  explicit Renderer(const model::RobotModel& model, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // A colour image seen by `camera` placed at world_T_optical (optical frame: z forward,
  // x right, y down). world_T_links holds one world pose per model link, in model order
  // (what model::Kinematics::link_poses returns). With RenderOptions::noise_stddev > 0,
  // seeded Gaussian noise is added. Throws std::invalid_argument for an invalid camera
  // (naming the field) or a wrong number of link poses.
  cv::Mat render_color(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical,
                       const std::vector<Eigen::Isometry3d>& world_T_links);

  // Depth along the optical axis (m), CV_32FC1, +infinity where nothing was drawn
  // (beyond far_m or background). Never noisy. Throws as render_color.
  cv::Mat render_depth(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical,
                       const std::vector<Eigen::Isometry3d>& world_T_links);

  // Left and right eye with the same intrinsics and the same link poses, drawn in one
  // pass into one framebuffer and read back together. Throws as render_color.
  StereoImages render_stereo(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_left,
                             const Eigen::Isometry3d& world_T_right,
                             const std::vector<Eigen::Isometry3d>& world_T_links);
  // As above, but only `regions` of each eye are drawn (scissored) and read back; the
  // rest of each image is the background colour. Inside a region the pixels are those
  // of the whole image of the same exposure, noise included; the noise is drawn for the
  // regions' pixels only, and the background outside them has none. Regions are clipped
  // to the image. Throws as render_color.
  StereoImages render_stereo(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_left,
                             const Eigen::Isometry3d& world_T_right,
                             const std::vector<Eigen::Isometry3d>& world_T_links, const StereoRegions& regions);

  // An extra sphere not in the model (the simulator's target LED, say), centred at
  // position_world (m) with radius_m > 0 and colour rgba in [0, 1]; emissive spheres are
  // drawn unlit. Replaces a marker of the same name. Throws std::invalid_argument for a
  // non-positive radius or a colour outside [0, 1].
  void set_marker(const std::string& name, const Eigen::Vector3d& position_world, double radius_m,
                  const Eigen::Vector4d& rgba, bool emissive);
  // Removes the marker if there is one of that name.
  void remove_marker(const std::string& name);

  // The noise of the next render is that of `camera`'s exposure number `exposure` (a
  // stereo render's eyes are two streams of it): the same exposure drawn again, whole or
  // in regions, gets the same noise at every pixel. After each render the number counts
  // on by one, so renders that nobody numbers each get new noise (from exposure 0,
  // camera 0).
  void set_noise_exposure(std::uint64_t exposure, std::uint32_t camera);

  const RenderOptions& options() const;
  const EglContext& context() const;
  int link_count() const;
  // The widest and tallest target this OpenGL can draw (px): the least of its renderbuffer,
  // texture and viewport limits. A stereo pair is drawn side by side, 2 x width wide.
  int max_target_side() const;
  // Objects (model parts and markers) the last render drew, summed over its eyes: those
  // that can cover a pixel of the image or of the region asked for (the ground is not
  // counted).
  int objects_drawn() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eyehand::render
