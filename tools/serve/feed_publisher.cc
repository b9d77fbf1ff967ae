#include "tools/serve/feed_publisher.h"

#include "rig/ground_truth.h"
#include "rig/rig.h"

namespace eyehand::serve {

namespace {

// A frame read as regions of interest holds what the camera saw only inside them
// (rig/stereo_camera.h): the rest is shown black rather than whatever the buffer held.
cv::Mat seen_part(const cv::Mat& image, const cv::Rect& valid) {
  const cv::Rect whole(0, 0, image.cols, image.rows);
  if (valid.empty() || (valid & whole) == whole) return image.clone();
  cv::Mat out(image.size(), image.type(), cv::Scalar::all(0));
  image(valid & whole).copyTo(out(valid & whole));
  return out;
}

}  // namespace

FeedPublisher::FeedPublisher(rig::Rig& rig, LiveFeed& feed, ViewerMode mode) : feed_(feed) {
  scene_.rig_name = rig.config().name;
  scene_.mode = mode;
  scene_.tick_seconds = rig.tick_seconds();
  for (const std::string& name : rig.joint_group_names()) scene_.groups.emplace_back(name, rig.joint_group(name).spec());
  if (rig.has_stereo()) {
    const rig::StereoSpec& s = rig.stereo().spec();
    scene_.cameras.push_back({"left", "left eye", s.width, s.height, s.cx, s.cy, true});
    scene_.cameras.push_back({"right", "right eye", s.width, s.height, s.cx, s.cy, true});
  }
  for (const std::string& name : rig.camera_names()) {
    const rig::CameraSpec& s = rig.camera(name).spec();
    scene_.cameras.push_back({name, name, s.width, s.height, s.cx, s.cy, false});
  }
  if (!rig.config().model.empty()) {
    scene_.model = rig.model();
    poser_.emplace(scene_.model, rig.config().home);
    rig::Observation none;
    scene_.view = framing_view(*scene_.model, link_poses(rig, none));
  }
}

std::vector<Eigen::Isometry3d> FeedPublisher::link_poses(rig::Rig& rig, const rig::Observation& observation) {
  std::vector<Eigen::Isometry3d> poses;
  if (!poser_) return poses;
  if (const rig::GroundTruth* truth = rig.ground_truth(); truth && poser_->from_ground_truth(*truth, poses)) return poses;
  return poser_->from_joint_states(observation.joints, scene_.groups);
}

std::vector<Eigen::Isometry3d> FeedPublisher::object_poses(rig::Rig& rig) const {
  std::vector<Eigen::Isometry3d> poses;
  const rig::GroundTruth* truth = rig.ground_truth();
  for (const ViewerObject& object : scene_.objects) {
    Eigen::Isometry3d pose = object.pose;
    if (truth && !truth->link_pose(object.name, pose)) pose = object.pose;
    poses.push_back(pose);
  }
  return poses;
}

void FeedPublisher::publish(rig::Rig& rig, const rig::Observation& observation, const StateExtras& extras, bool images) {
  feed_.publish_state(state_message(rig, observation, link_poses(rig, observation), object_poses(rig), extras));
  if (images && observation.has_frame && rig.has_stereo()) {
    feed_.publish_image("left", seen_part(observation.frame.left, observation.frame.left_valid));
    feed_.publish_image("right", seen_part(observation.frame.right, observation.frame.right_valid));
  }
}

void FeedPublisher::publish_image(const std::string& camera, const cv::Mat& bgr) { feed_.publish_image(camera, bgr.clone()); }

}  // namespace eyehand::serve
