// What the viewer page is told once, when it loads: the rig's joint groups (one slider per
// joint), its cameras, and the robot's 3-D scene (every link's visuals: URDF primitives as
// shapes, meshes as triangle buffers fetched apart), with a first view that frames it.
// The page then moves the links by the poses each state message carries (state_message.h).
#pragma once

#include "model/robot_model.h"
#include "rig/joint_group.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::serve {

// How the viewer's rig is driven, which decides what the page offers.
enum class ViewerMode {
  kLive,      // `eyehand serve` on a live rig: sliders command it
  kPlayback,  // `eyehand serve` on a recording: a timeline, no commands
  kWatch,     // a protocol drives the rig (`eyehand train --serve`): the page only watches
};
const char* viewer_mode_name(ViewerMode mode);

// A camera image stream the page shows.
struct ViewerCamera {
  std::string name;         // stream name: "left", "right", or the mono camera's component name
  std::string label;        // what the page writes above it
  int width = 0, height = 0;  // px
  double cx = 0.0, cy = 0.0;  // principal point (px): the fixation reference of an eye
  bool stereo_eye = false;  // LED detections and the fixation point are drawn over it
};

// The 3-D view's first camera (world frame, z up), as three.js's PerspectiveCamera takes
// it: from `eye` toward `target`, vertical field of view in degrees.
struct ViewerView {
  Eigen::Vector3d eye{2.5, -2.5, 2.0};
  Eigen::Vector3d target{0.0, 0.0, 0.8};
  double fov_deg = 45.0;
};

// A body of the scene beside the robot (a box on the table, a ball, another robot held
// rigid): drawn as its visuals at `pose` (world frame); the state moves it when the
// simulator's ground truth knows a frame of its name (rig/ground_truth.h), else it stays
// where it starts.
struct ViewerObject {
  std::string name;
  std::vector<model::Visual> visuals;  // each with its origin in the body, geometry and colour
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct SceneDescription {
  std::string rig_name;
  ViewerMode mode = ViewerMode::kLive;
  double tick_seconds = 0.040;
  std::uint64_t last_tick = 0;  // kPlayback: the recording's last tick
  std::vector<std::pair<std::string, rig::JointGroupSpec>> groups;  // rig order
  std::vector<ViewerCamera> cameras;
  // The robot; null for a rig that names none (then the page shows no 3-D scene).
  std::shared_ptr<const model::RobotModel> model;
  std::vector<ViewerObject> objects;
  ViewerView view;
};

struct ViewerScene {
  struct File {
    std::string content_type;
    std::string bytes;
  };
  std::string json;                 // the page's GET /api/scene
  std::vector<std::string> meshes;  // GET /api/mesh/N: little-endian float32 positions (xyz),
                                    // normals (xyz), colours (rgba, when the file had them),
                                    // texture coordinates (uv, when it has textures), then
                                    // uint32 triangle indices; counts and flags in the JSON
  std::vector<File> textures;       // GET /api/texture/N: the image files textured meshes name
  std::vector<std::string> cameras; // the stream names, GET /stream/NAME.mjpg
};

// Throws std::invalid_argument naming the link and the visual (or the object) for a mesh
// whose triangles were not loaded, or a primitive with a size that is not positive, and
// std::runtime_error naming a texture image that cannot be read.
ViewerScene describe_scene(const SceneDescription& description);

// A view that frames the whole robot: every visual's extent at `world_T_links` (model
// order), seen from the front-left and above so that the arm's links overlap little.
// Throws std::invalid_argument when the poses do not match the model's links.
ViewerView framing_view(const model::RobotModel& model, const std::vector<Eigen::Isometry3d>& world_T_links);

// [x, y, z, qx, qy, qz, qw]: a pose as three.js sets position and quaternion.
std::vector<double> pose_array(const Eigen::Isometry3d& pose);

}  // namespace eyehand::serve
