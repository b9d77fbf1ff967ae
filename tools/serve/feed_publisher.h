// Turns what the rig's driving thread sees into the viewer's feed: the scene the page loads
// once (groups, cameras, robot), then per tick the state message and the camera images.
// Shared by `eyehand serve`'s own loop (rig_driver.h) and a protocol's (watch_observer.h).
#pragma once

#include "rig/observation.h"
#include "tools/serve/link_poses.h"
#include "tools/serve/live_feed.h"
#include "tools/serve/state_message.h"
#include "tools/serve/viewer_scene.h"

#include <memory>
#include <optional>
#include <string>

namespace eyehand::rig {
class Rig;
}

namespace eyehand::serve {

class FeedPublisher {
 public:
  // Reads the rig's groups, cameras and robot model (a rig that names no model gets no 3-D
  // scene); the rig must be configured. Throws what Rig::model() throws for a bad URDF.
  // Scene objects beside the robot go into scene().objects: once the simulator describes
  // its bodies, this is where they are read.
  FeedPublisher(rig::Rig& rig, LiveFeed& feed, ViewerMode mode);

  SceneDescription& scene() { return scene_; }
  const SceneDescription& scene() const { return scene_; }

  // The state message of `observation`, with the links posed from the rig's ground truth
  // or its joint states; with `images`, the stereo frame (when it has one) too.
  void publish(rig::Rig& rig, const rig::Observation& observation, const StateExtras& extras, bool images);
  // A mono camera's image (copied).
  void publish_image(const std::string& camera, const cv::Mat& bgr);

 private:
  std::vector<Eigen::Isometry3d> link_poses(rig::Rig& rig, const rig::Observation& observation);
  // The scene objects' poses: the ground truth's frame of each one's name when it has one
  // (a body the simulator moves), else where the object starts.
  std::vector<Eigen::Isometry3d> object_poses(rig::Rig& rig) const;

  LiveFeed& feed_;
  SceneDescription scene_;
  std::optional<LinkPoser> poser_;
};

}  // namespace eyehand::serve
