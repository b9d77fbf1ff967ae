#include "rig/backends/sim/sim_components.h"

#include "rig/backends/sim/joint_playback.h"

#include "model/home_posture.h"
#include "model/kinematics.h"
#include "rig/backends/sim/camera_mount.h"
#include "rig/backends/sim/sim_backend.h"

#include <algorithm>
#include <cmath>
#include <iostream>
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
    poses_ = shown.empty() ? world->link_poses() : link_poses_showing(*this);
    poses_tick_ = ticks;
  }
  return poses_;
}

const std::vector<Eigen::Isometry3d>& SimShared::render_poses() {
  if (!render_scene) return link_poses();
  if (!is_current(render_age_)) {
    object_poses_.clear();
    for (int body : object_bodies) object_poses_.push_back(world->body_pose(body));
    render_scene->poses(link_poses(), object_poses_, render_poses_);
    render_age_ = frame_age();
  }
  return render_poses_;
}

render::Renderer& SimShared::renderer_or_make() {
  if (!renderer) {
    // A robot without <visual> renders as nothing at all: said once, when a camera first needs it.
    const auto& links = model().links;
    if (std::all_of(links.begin(), links.end(), [](const model::Link& l) { return l.visuals.empty(); })) {
      std::cerr << "warning: " << model().source_file.string() << ": the robot '" << model().name
                << "' has no <visual> geometry: it is not drawn, and every image shows only the floor and the scene's objects\n";
    }
    renderer = std::make_unique<render::Renderer>(render_scene ? render_scene->model : model(), render_options);
    if (target) renderer->set_marker("target", *target, target_radius, target_rgba, true);
  }
  return *renderer;
}

namespace {

// The shipped rig's joints for a group of that name, when this URDF has them all.
std::string movable_joint_list(const model::RobotModel& model) {
  std::string out;
  for (int j : model.movable_joints()) out += (out.empty() ? "" : ", ") + model.joints[j].name;
  return out.empty() ? "none" : out;
}

}  // namespace

render::PinholeCamera read_pinhole(const Params& p) {
  render::PinholeCamera camera;
  camera.width = p.get_in<int>("width", 640, 1, kMaxImageSide, "px");
  camera.height = p.get_in<int>("height", 480, 1, kMaxImageSide, "px");
  const double f_default = kDefaultFocalPx * camera.width / 640.0;
  camera.fx = p.get<double>("fx", f_default);
  camera.fy = p.get<double>("fy", f_default);
  camera.cx = p.get<double>("cx", (camera.width - 1) / 2.0);
  camera.cy = p.get<double>("cy", (camera.height - 1) / 2.0);
  camera.near_m = p.get<double>("near", camera.near_m);
  camera.far_m = p.get<double>("far", camera.far_m);
  p.finish();
  try {
    camera.validate();
  } catch (const std::invalid_argument& e) {
    p.fail("", e.what());
  }
  return camera;
}

SimJointGroup::SimJointGroup(const ComponentContext& ctx, SimShared& shared) : JointGroup(ctx.name), shared_(shared) {
  const Params& p = ctx.params;
  std::vector<std::string> names = model::shipped_group_joints(ctx.name, shared.model());
  if (!p.has("joints") && names.empty()) {
    p.fail("joints", "missing: name the joints of this group; the URDF '" + shared.model().source_file.string() +
                         "' has these movable joints: " + movable_joint_list(shared.model()));
  }
  if (p.has("joints")) names = p.require<std::vector<std::string>>("joints");
  if (names.empty()) p.fail("joints", "expected at least one joint name");
  p.finish();
  for (const auto& n : names) {
    if (!shared.model().has_joint(n)) {
      p.fail("joints", "the URDF '" + shared.model().source_file.string() + "' has no joint '" + n +
                          "' (its movable joints: " + movable_joint_list(shared.model()) + ")");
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
    spec_.control_modes = {ControlMode::kPosition, ControlMode::kVelocity, ControlMode::kEffort};  // the plant takes torques
    q_index_.push_back(static_cast<int>(it - shared.movable.begin()));
    shared.claimed.push_back(q_index_.back());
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
  for (std::size_t i = 0; i < q_index_.size(); ++i) {
    shared_.targets[q_index_[i]] = targets[i];
    shared_.command_modes.mode[q_index_[i]] = ControlMode::kPosition;
  }
  return Status::ok();
}

Status SimJointGroup::do_write_velocity(const std::vector<double>& velocities) {
  const sim::JointState& js = shared_.joint_state();
  for (std::size_t i = 0; i < q_index_.size(); ++i) {
    const int q = q_index_[i];
    // The moving target starts where the joint is.
    if (shared_.command_modes.mode[q] != ControlMode::kVelocity) shared_.targets[q] = js.position[q];
    shared_.command_modes.mode[q] = ControlMode::kVelocity;
    shared_.command_modes.value[q] = velocities[i];
  }
  return Status::ok();
}

Status SimJointGroup::do_write_effort(const std::vector<double>& efforts) {
  for (std::size_t i = 0; i < q_index_.size(); ++i) {
    shared_.command_modes.mode[q_index_[i]] = ControlMode::kEffort;
    shared_.command_modes.value[q_index_[i]] = efforts[i];
  }
  return Status::ok();
}

SimStereoCamera::SimStereoCamera(const ComponentContext& ctx, SimShared& shared)
    : StereoCamera(ctx.name), shared_(shared), params_(ctx.params) {
  const Params& p = ctx.params;
  shared.camera = StereoMount::read(ctx.name, p, shared.model(), shared.link_poses());
  camera_ = read_pinhole(p);
  spec_ = StereoSpec{camera_, spec_.baseline_m};  // the renderer's eye is the spec's (one pinhole type)
}

void SimStereoCamera::do_configure() {
  spec_.baseline_m = mount().baseline(shared_.link_poses());
  set_spec(spec_);  // throws for a zero baseline
  // Refused here, naming the key: a pair beyond the GL limit would render nothing and a
  // dump of it would hold no frame.
  const int max_side = shared_.renderer_or_make().max_target_side();
  if (2 * camera_.width > max_side) {
    params_.fail("width", std::to_string(camera_.width) + " px per eye: the pair is drawn side by side, " +
                              std::to_string(2 * camera_.width) + " px wide, beyond this OpenGL's limit of " +
                              std::to_string(max_side) + " px (at most " + std::to_string(max_side / 2) + " per eye)");
  }
  if (camera_.height > max_side) {
    params_.fail("height", std::to_string(camera_.height) + " px is beyond this OpenGL's limit of " +
                               std::to_string(max_side) + " px");
  }
  drawn_ = {};
}

Status SimStereoCamera::do_read(StereoFrame& frame) {
  // Regions clipped to the image; one that misses the image asks for the whole.
  const cv::Rect whole(0, 0, camera_.width, camera_.height);
  auto clipped = [&](const cv::Rect& r) { return (r & whole).empty() || (r & whole) == whole ? cv::Rect() : r & whole; };
  const render::StereoRegions wanted{clipped(requested_left()), clipped(requested_right())};
  if (!shared_.is_current(drawn_) || wanted.left != drawn_regions_.left || wanted.right != drawn_regions_.right) {
    const auto& poses = shared_.link_poses();
    try {
      render::Renderer& renderer = shared_.renderer_or_make();
      const auto& drawn = shared_.render_poses();
      // One exposure a tick: a region frame and the whole frame read again at that
      // instant carry the same sensor noise, as one readout of the sensor would.
      renderer.set_noise_exposure(shared_.ticks, 0);
      const Eigen::Isometry3d left = mount().world_T_left(poses), right = mount().world_T_right(poses);
      render::StereoImages images = wanted.left.empty() && wanted.right.empty()
                                        ? renderer.render_stereo(camera_, left, right, drawn)
                                        : renderer.render_stereo(camera_, left, right, drawn, wanted);
      frame_.left = std::move(images.left);
      frame_.right = std::move(images.right);
    } catch (const std::exception& e) {
      return {StatusCode::kDeviceError, std::string("sim camera '") + name() + "': " + e.what()};
    }
    frame_.stamp = shared_.frame_stamp();
    frame_.left_valid = wanted.left;
    frame_.right_valid = wanted.right;
    drawn_ = shared_.frame_age();
    drawn_regions_ = wanted;
  }
  frame = frame_;
  return Status::ok();
}

SimCamera::SimCamera(const ComponentContext& ctx, SimShared& shared)
    : Camera(ctx.name), shared_(shared), mount_(MonoMount::read(ctx.name, ctx.params, shared.model(), shared.link_poses())),
      noise_camera_(static_cast<std::uint32_t>(shared.mono_cameras.size() + 1)) {
  camera_ = read_pinhole(ctx.params);
  shared.mono_cameras.emplace_back(ctx.name, mount_);  // for the ground truth and info
}

void SimCamera::do_configure() {
  set_spec({camera_.width, camera_.height, camera_.fx, camera_.fy, camera_.cx, camera_.cy});
  shared_.renderer_or_make();
  drawn_ = {};
}

Status SimCamera::do_read(CameraFrame& frame) {
  if (!shared_.is_current(drawn_)) {
    const auto& poses = shared_.link_poses();
    try {
      render::Renderer& renderer = shared_.renderer_or_make();
      renderer.set_noise_exposure(shared_.ticks, noise_camera_);
      frame_.image = renderer.render_color(camera_, mount_.world_T_optical(poses), shared_.render_poses());
    } catch (const std::exception& e) {
      return {StatusCode::kDeviceError, std::string("sim camera '") + name() + "': " + e.what()};
    }
    frame_.stamp = shared_.frame_stamp();
    drawn_ = shared_.frame_age();
  }
  frame = frame_;
  return Status::ok();
}

}  // namespace eyehand::rig::simb

namespace eyehand::rig {

std::vector<SimCameraDescription> describe_sim_cameras(const RigConfig& config,
                                                       const std::shared_ptr<const model::RobotModel>& model) {
  const model::Kinematics kinematics(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kinematics.dof());
  auto set = [&](const std::string& joint, double value) {
    if (!model->has_joint(joint)) return;
    const int j = model->joint_index(joint);
    if (model->joints[j].movable()) q[kinematics.q_index(j)] = value;
  };
  for (const auto& [joint, value] : model::home_posture()) set(joint, value);
  for (const auto& [joint, value] : config.home) set(joint, value);
  const std::vector<Eigen::Isometry3d> rest = kinematics.link_poses(kinematics.clamp(q));
  std::vector<SimCameraDescription> out;
  for (const auto& c : config.components) {
    if (c.backend != "sim" || c.kind == ComponentKind::kJointGroup) continue;
    SimCameraDescription d;
    d.component = c.name;
    d.stereo = c.kind == ComponentKind::kStereoCamera;
    if (d.stereo) {
      const simb::StereoMount mount = simb::StereoMount::read(c.name, c.params, *model, rest);
      d.baseline = mount.baseline(rest);
      d.mount = mount.description();
      d.left_frame = mount.left_name();
      d.right_frame = mount.right_name();
    } else {
      const simb::MonoMount mount = simb::MonoMount::read(c.name, c.params, *model, rest);
      d.mount = mount.description();
      d.frame = mount.name();
    }
    const render::PinholeCamera pinhole = simb::read_pinhole(c.params);
    d.eye = {pinhole.width, pinhole.height, pinhole.fx, pinhole.fy, pinhole.cx, pinhole.cy};
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace eyehand::rig
