#include "tools/serve/state_message.h"

#include "rig/rig.h"
#include "tools/serve/viewer_scene.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace eyehand::serve {

namespace {

using nlohmann::json;

json point_or_null(const std::optional<Eigen::Vector2d>& p) {
  if (!p || !p->allFinite()) return nullptr;
  return {p->x(), p->y()};
}

json marks_json(const EyeMarks& m) {
  return {{"red", point_or_null(m.red)}, {"blue", point_or_null(m.blue)}, {"fixation", {m.fixation.x(), m.fixation.y()}}};
}

// NaN and infinity are no JSON numbers: a joint a device could not read is null.
json numbers(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(std::isfinite(v) ? json(v) : json(nullptr));
  return out;
}

}  // namespace

std::string state_message(rig::Rig& rig, const rig::Observation& observation,
                          const std::vector<Eigen::Isometry3d>& links, const std::vector<Eigen::Isometry3d>& objects,
                          const StateExtras& extras) {
  json groups = json::array();
  for (const rig::GroupObservation& g : observation.joints) {
    json entry = {{"name", g.name}, {"position", numbers(g.state.position)}, {"status", g.status.to_string()}};
    // A recording's commands are not the replaying rig's: it accepts and ignores them.
    if (!extras.playback && rig.has_joint_group(g.name)) {
      rig::JointGroup& group = rig.joint_group(g.name);
      entry["command"] = numbers(group.last_command());
      entry["goal"] = numbers(group.goal());
    }
    groups.push_back(std::move(entry));
  }
  json poses = json::array();
  for (const auto& pose : links) poses.push_back(pose_array(pose));
  json object_poses = json::array();
  for (const auto& pose : objects) object_poses.push_back(pose_array(pose));
  // The frame's instant; a rig without a stereo camera has the first group's.
  double time = observation.frame.stamp.seconds();
  if (!observation.has_frame && !observation.joints.empty()) time = observation.joints.front().state.stamp.seconds();
  json j = {{"tick", observation.tick},
            {"time", time},
            {"groups", std::move(groups)},
            {"links", std::move(poses)},
            {"objects", std::move(object_poses)},
            {"marks", {{"left", marks_json(extras.left)}, {"right", marks_json(extras.right)}}},
            {"fixation_error_px", extras.fixation_error_px ? json(*extras.fixation_error_px) : json(nullptr)},
            {"status", extras.status},
            {"stopped", rig.emergency_stopped()},
            {"activity", extras.activity}};
  if (extras.playback) {
    j["playback"] = {{"playing", extras.playing}, {"tick", observation.tick}, {"last_tick", extras.last_tick}};
  }
  return j.dump();
}

}  // namespace eyehand::serve
