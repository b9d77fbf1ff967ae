#include "rig/backends/sim/sim_components.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eyehand::rig::simb {

const sim::JointState& SimShared::joint_state() {
  if (state_tick_ != ticks) {
    state_ = world->joint_state();
    state_tick_ = ticks;
  }
  return state_;
}

const std::vector<Eigen::Isometry3d>& SimShared::link_poses() {
  if (poses_tick_ != ticks) {
    poses_ = world->link_poses();
    poses_tick_ = ticks;
  }
  return poses_;
}

render::Renderer& SimShared::renderer_or_make() {
  if (!renderer) {
    renderer = std::make_unique<render::Renderer>(model(), render_options);
    if (target) renderer->set_marker("target", *target, target_radius, target_rgba, true);
  }
  return *renderer;
}

namespace {

std::vector<std::string> default_joints(const std::string& group) {
  if (group == "arm") {
    std::vector<std::string> j;
    for (int i = 1; i <= 7; ++i) j.push_back("arm_joint_" + std::to_string(i));
    return j;
  }
  if (group == "head") return {"head_pan_joint", "head_tilt_joint"};
  if (group == "gripper") return {"gripper_finger_left_joint", "gripper_finger_right_joint"};
  return {};
}

}  // namespace

SimJointGroup::SimJointGroup(const ComponentContext& ctx, SimShared& shared) : JointGroup(ctx.name), shared_(shared) {
  const Params& p = ctx.params;
  std::vector<std::string> names = default_joints(ctx.name);
  if (p.has("joints") || names.empty()) names = p.require<std::vector<std::string>>("joints");
  if (names.empty()) p.fail("joints", "expected at least one joint name");
  p.finish();
  for (const auto& n : names) {
    if (!shared.model().has_joint(n)) {
      p.fail("joints", "the URDF '" + shared.model().source_file.string() + "' has no joint '" + n + "'");
    }
    const int model_index = shared.model().joint_index(n);
    const auto it = std::find(shared.movable.begin(), shared.movable.end(), model_index);
    if (it == shared.movable.end()) p.fail("joints", "joint '" + n + "' is fixed, it cannot be commanded");
    const model::Joint& j = shared.model().joints[model_index];
    JointSpec s;
    s.name = n;
    s.kind = j.type == model::JointType::kPrismatic ? JointKind::kPrismatic : JointKind::kRevolute;
    s.lower = std::isfinite(j.lower) ? j.lower : -M_PI;
    s.upper = std::isfinite(j.upper) ? j.upper : M_PI;
    s.max_velocity = j.velocity;
    s.max_effort = j.effort;
    spec_.joints.push_back(s);
    q_index_.push_back(static_cast<int>(it - shared.movable.begin()));
  }
}

Status SimJointGroup::do_read(JointGroupState& state) {
  const sim::JointState& js = shared_.joint_state();
  state.stamp.time_ns = shared_.now_ns();
  state.stamp.domain = ClockDomain::kSimulation;
  state.stamp.sequence = shared_.ticks;
  for (std::size_t i = 0; i < q_index_.size(); ++i) {
    state.position[i] = js.position[q_index_[i]];
    state.velocity[i] = js.velocity[q_index_[i]];
    state.effort[i] = js.effort[q_index_[i]];
  }
  return Status::ok();
}

Status SimJointGroup::do_write(const std::vector<double>& targets) {
  for (std::size_t i = 0; i < q_index_.size(); ++i) shared_.targets[q_index_[i]] = targets[i];
  return Status::ok();
}

SimStereoCamera::SimStereoCamera(const ComponentContext& ctx, SimShared& shared) : StereoCamera(ctx.name), shared_(shared) {
  const Params& p = ctx.params;
  const std::string left = p.get<std::string>("left_frame", "camera_left_optical_frame");
  const std::string right = p.get<std::string>("right_frame", "camera_right_optical_frame");
  for (const auto& [key, link] : {std::pair{"left_frame", left}, std::pair{"right_frame", right}}) {
    if (!shared.model().has_link(link)) p.fail(key, "the URDF has no link '" + link + "'");
  }
  left_link_ = shared.model().link_index(left);
  right_link_ = shared.model().link_index(right);
  camera_.width = p.get_in<int>("width", 640, 1, kMaxImageSide, "px");
  camera_.height = p.get_in<int>("height", 480, 1, kMaxImageSide, "px");
  const double f_default = 686.2 * camera_.width / 640.0;
  camera_.fx = p.get<double>("fx", f_default);
  camera_.fy = p.get<double>("fy", f_default);
  camera_.cx = p.get<double>("cx", (camera_.width - 1) / 2.0);
  camera_.cy = p.get<double>("cy", (camera_.height - 1) / 2.0);
  camera_.near_m = p.get<double>("near", camera_.near_m);
  camera_.far_m = p.get<double>("far", camera_.far_m);
  p.finish();
  try {
    camera_.validate();
  } catch (const std::invalid_argument& e) {
    p.fail("", e.what());
  }
  spec_.width = camera_.width;
  spec_.height = camera_.height;
  spec_.fx = camera_.fx;
  spec_.fy = camera_.fy;
  spec_.cx = camera_.cx;
  spec_.cy = camera_.cy;
}

void SimStereoCamera::do_configure() {
  const auto& poses = shared_.link_poses();
  const Eigen::Isometry3d left_T_right = poses[left_link_].inverse() * poses[right_link_];
  spec_.baseline = left_T_right.translation().norm();
  set_spec(spec_);  // throws for a zero baseline
  shared_.renderer_or_make();
  frame_tick_ = ~0ull;
}

Status SimStereoCamera::do_read(StereoFrame& frame) {
  if (frame_tick_ != shared_.ticks || frame_scene_ != shared_.scene_version) {
    const auto& poses = shared_.link_poses();
    try {
      render::StereoImages images =
          shared_.renderer_or_make().render_stereo(camera_, poses[left_link_], poses[right_link_], poses);
      frame_.left = std::move(images.left);
      frame_.right = std::move(images.right);
    } catch (const std::exception& e) {
      return {StatusCode::kDeviceError, std::string("sim camera '") + name() + "': " + e.what()};
    }
    frame_.stamp.time_ns = shared_.now_ns();
    frame_.stamp.domain = ClockDomain::kSimulation;
    frame_.stamp.sequence = shared_.ticks;
    frame_tick_ = shared_.ticks;
    frame_scene_ = shared_.scene_version;
  }
  frame = frame_;
  return Status::ok();
}

}  // namespace eyehand::rig::simb
