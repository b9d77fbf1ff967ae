#include "rig/backends/sim/sim_backend.h"

#include "model/composition.h"
#include "model/home_posture.h"

#include "rig/backends/sim/command_modes.h"
#include "rig/backends/sim/joint_playback.h"
#include "rig/backends/sim/base_placement.h"
#include "rig/backends/sim/physics_settings.h"
#include "rig/backends/sim/scene_settings.h"
#include "rig/backends/sim/sim_components.h"

#include "sim/render/render_info.h"
#include "model/core/units.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace eyehand::rig {

namespace {

using simb::SimShared;

// The ground truth's name for the target ball when it is a body (target: {body: true}).
const char* const kTargetBodyName = "target";


// Where the simulated rig starts: the experiments' home (model/home_posture.h) with the
// shoulder and elbow mid-range and the head tilted onto the workspace.
std::vector<std::pair<std::string, double>> start_posture() {
  std::vector<std::pair<std::string, double>> q = model::home_posture();
  q.insert(q.end(), {{"arm_joint_2", -5 * kRadPerDeg}, {"arm_joint_4", 70 * kRadPerDeg}, {"head_tilt_joint", -20 * kRadPerDeg}});
  return q;
}

class SimTargetPlacer final : public TargetPlacer {
 public:
  explicit SimTargetPlacer(SimShared& s) : s_(s) {}
  Status place(const Eigen::Vector3d& p) override {
    if (!p.allFinite()) return {StatusCode::kInvalidArgument, "target position is not finite"};
    s_.target = p;
    ++s_.scene_version;
    if (s_.target_body >= 0) s_.world->set_body_pose(s_.target_body, Eigen::Isometry3d(Eigen::Translation3d(p)));
    if (s_.renderer) s_.renderer->set_marker("target", p, s_.target_radius, s_.target_rgba, true);
    return Status::ok();
  }
  Status hide() override {
    s_.target.reset();
    ++s_.scene_version;
    if (s_.target_body >= 0) s_.world->set_body_pose(s_.target_body, Eigen::Isometry3d(Eigen::Translation3d(SimShared::kTargetParking)));
    if (s_.renderer) s_.renderer->remove_marker("target");
    return Status::ok();
  }
  std::optional<Eigen::Vector3d> position() const override { return s_.target; }

 private:
  SimShared& s_;
};

class SimGroundTruth final : public GroundTruth {
 public:
  explicit SimGroundTruth(SimShared& s) : s_(s) {}
  Status link_pose(const std::string& link, Eigen::Isometry3d& world_T_link) const override {
    if (s_.camera && !s_.model().has_link(link)) {
      if (link == s_.camera->left_name()) return world_T_link = s_.camera->world_T_left(s_.link_poses()), Status::ok();
      if (link == s_.camera->right_name()) return world_T_link = s_.camera->world_T_right(s_.link_poses()), Status::ok();
    }
    for (const auto& [component, m] : s_.mono_cameras) {
      if (link == m.name() && !s_.model().has_link(link)) return world_T_link = m.world_T_optical(s_.link_poses()), Status::ok();
    }
    if (!s_.model().has_link(link)) {
      if (link == kTargetBodyName && s_.target_body >= 0) return world_T_link = s_.world->body_pose(s_.target_body), Status::ok();
      for (std::size_t i = 0; i < s_.objects.size(); ++i)
        if (s_.objects[i].name == link) return world_T_link = s_.world->body_pose(s_.object_bodies[i]), Status::ok();
      return {StatusCode::kInvalidArgument, "the URDF has no link '" + link + "' (and the scene no such object)"};
    }
    world_T_link = s_.link_poses()[s_.model().link_index(link)];
    return Status::ok();
  }
  std::vector<std::string> link_names() const override {
    std::vector<std::string> out;
    for (const auto& l : s_.model().links) out.push_back(l.name);
    if (s_.camera && !s_.model().has_link(s_.camera->left_name())) {
      out.push_back(s_.camera->left_name());
      out.push_back(s_.camera->right_name());
    }
    for (const auto& [component, m] : s_.mono_cameras)
      if (!s_.model().has_link(m.name())) out.push_back(m.name());
    for (const SceneObject& o : s_.objects) out.push_back(o.name);
    if (s_.target_body >= 0 && !s_.model().has_link(kTargetBodyName)) out.push_back(kTargetBodyName);
    return out;
  }
  std::string left_camera_frame() const override {
    return s_.camera ? s_.camera->left_name() : GroundTruth::left_camera_frame();
  }
  std::string right_camera_frame() const override {
    return s_.camera ? s_.camera->right_name() : GroundTruth::right_camera_frame();
  }
  std::string camera_frame(const std::string& component) const override {
    for (const auto& [name, m] : s_.mono_cameras)
      if (name == component) return m.name();
    return "";
  }

 private:
  SimShared& s_;
};

class SimBackend final : public Backend, public SimClock {
 public:
  explicit SimBackend(const BackendContext& ctx) : tick_seconds_(ctx.tick_seconds), targets_(s_), truth_(s_), playback_(s_) {
    const Params& p = ctx.params;
    // The rig's model (top-level model:, or this section's urdf:, which parsing has
    // already checked are the same file).
    const std::filesystem::path urdf = p.has("urdf") ? p.require_path("urdf") : ctx.model;
    if (urdf.empty()) p.fail("urdf", "missing: name the robot's URDF as the rig's model: (or here as urdf:)");

    const simb::PhysicsSettings settings = simb::read_physics_settings(ctx);
    const sim::PhysicsOptions& physics = settings.physics;
    const sim::PositionServoOptions& servo = settings.servo;

    const simb::SceneSettings scene = simb::read_scene_settings(p, ctx.seed);
    s_.render_options = scene.render;
    s_.target_radius = scene.target_radius;
    s_.target_rgba = scene.target_rgba;
    s_.objects = ctx.scene.objects;

    std::vector<std::pair<std::string, double>> initial = start_posture();
    initial.insert(initial.end(), ctx.home.begin(), ctx.home.end());  // the rig file's home: replaces ours
    const Params init = p.section("initial");
    for (const std::string& joint : init.keys("joint")) initial.emplace_back(joint, init.require<double>(joint));
    p.finish();

    std::shared_ptr<const model::RobotModel> robot;
    try {
      model::ModelAssembly assembly;  // as rig::model_assembly: the rig's model, the same robot
      assembly.urdf = urdf;
      assembly.attachments = ctx.model_attachments;
      assembly.world_T_root = ctx.model_base;
      assembly.fixed_joints = ctx.model_fixed_joints;
      assembly.package_roots = ctx.model_package_path;
      robot = std::make_shared<const model::RobotModel>(model::load_model(assembly));
    } catch (const std::exception& e) {
      p.fail("urdf", e.what());
    }
    s_.movable = robot->movable_joints();
    s_.command_modes.resize(s_.movable.size());
    s_.tick_ns = seconds_to_ns(tick_seconds_);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<int>(s_.movable.size()));
    for (const auto& [joint, value] : ctx.home)
      if (!robot->has_joint(joint))
        throw std::invalid_argument(ctx.rig_file.string() + ": home: the URDF has no joint '" + joint + "'");
    for (const auto& [joint, value] : initial) {
      if (!robot->has_joint(joint)) {
        if (init.has(joint)) init.fail(joint, "the URDF has no joint '" + joint + "'");
        continue;  // a home joint this URDF does not have
      }
      for (std::size_t i = 0; i < s_.movable.size(); ++i) {
        if (s_.movable[i] == robot->joint_index(joint)) q[static_cast<int>(i)] = value;
      }
    }
    std::vector<std::string> notes;
    s_.world = simb::make_placed_world(robot, physics, ctx.model_base_mode, q, notes);
    s_.servo = std::make_unique<sim::PositionServo>(*s_.world, servo);
    add_scene(ctx, scene);
    s_.world->check_initial_pose();  // at the rig's initial pose, reported now
    notes.insert(notes.end(), s_.world->warnings().begin(), s_.world->warnings().end());
    for (const std::string& w : notes) {
      std::cerr << "warning: " << s_.model().source_file.string() << ": " << w << "\n";
    }
    s_.servo->hold(q);
    s_.targets = s_.servo->targets();
    s_.invalidate();
    physics_ = physics;
  }

  // The rig file's objects and the target ball as physics bodies, and the renderer's
  // model of the robot with the objects.
  void add_scene(const BackendContext& ctx, const simb::SceneSettings& scene) {
    simb::check_object_names(ctx.scene, s_.model(), ctx.rig_file.string());
    for (const SceneObject& o : ctx.scene.objects)
      if (scene.target_body && o.name == kTargetBodyName)
        throw ConfigError(ctx.rig_file.string(), o.line, "scene.objects." + o.name,
                          "is the ground truth's name of the target ball (backends.sim.target.body): rename the object");
    const std::vector<simb::ObjectGeometry> geometry = simb::scene_geometry(ctx.scene, ctx.model_package_path, ctx.rig_file.string());
    for (std::size_t i = 0; i < geometry.size(); ++i) {
      s_.object_bodies.push_back(s_.world->add_body(simb::scene_body(ctx.scene.objects[i], geometry[i])));
    }
    if (!geometry.empty()) s_.render_scene = simb::scene_render_model(s_.model(), geometry);
    if (scene.target_body) {
      sim::SceneBody ball;
      ball.name = "target";
      model::Collision sphere;
      sphere.geometry.kind = model::Geometry::Kind::kSphere;
      sphere.geometry.radius = scene.target_radius;
      ball.shapes.push_back(sphere);
      ball.world_T_body.translation() = SimShared::kTargetParking;
      ball.collide = scene.target_collide;
      s_.target_body = s_.world->add_body(ball);
    }
  }

  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<simb::SimJointGroup>(ctx, s_);
  }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    return std::make_unique<simb::SimStereoCamera>(ctx, s_);
  }
  std::unique_ptr<Camera> make_camera(const ComponentContext& ctx) override {
    return std::make_unique<simb::SimCamera>(ctx, s_);
  }

  Status step() override {
    try {
      simb::step_with_command_modes(s_);
    } catch (const std::exception& e) {
      return {StatusCode::kDeviceError, std::string("physics: ") + e.what()};
    }
    ++s_.ticks;
    return Status::ok();
  }
  std::int64_t now_ns() const override { return s_.now_ns(); }
  double tick_seconds() const override { return tick_seconds_; }

  SimClock* clock() override { return this; }
  TargetPlacer* target_placer() override { return &targets_; }
  GroundTruth* ground_truth() override { return &truth_; }
  JointPlayback* joint_playback() override { return &playback_; }

  std::string info_json() const override {
    nlohmann::json j;
    j["urdf"] = std::filesystem::absolute(s_.model().source_file).lexically_normal().string();  // usable from any folder
    j["physics_time_step"] = physics_.time_step;
    j["physics_substeps"] = physics_.substeps_per_tick;
    j["physics_warnings"] = s_.world->warnings();
    j["floor_collides"] = physics_.floor;
    j["base_fixed"] = physics_.fixed_base;
    for (const SceneObject& o : s_.objects) j["scene_objects"].push_back(o.name);
    if (s_.camera) {
      j["camera"] = {{"mount", s_.camera->description()},
                     {"left_frame", s_.camera->left_name()},
                     {"right_frame", s_.camera->right_name()}};
    }
    for (const auto& [component, m] : s_.mono_cameras) j["cameras"][component] = {{"mount", m.description()}, {"frame", m.name()}};
    if (s_.renderer) {
      try {
        j["render"] = render::render_info(s_.render_options.device);
      } catch (const std::exception& e) {
        j["render"] = {{"error", e.what()}};
      }
      j["render_noise_stddev"] = s_.render_options.noise_stddev;
    }
    return j.dump();
  }

 private:
  double tick_seconds_;
  SimShared s_;
  SimTargetPlacer targets_;
  SimGroundTruth truth_;
  simb::SimJointPlayback playback_;
  sim::PhysicsOptions physics_;
};

}  // namespace

std::unique_ptr<Backend> make_sim_backend(const BackendContext& context) {
  return std::make_unique<SimBackend>(context);
}

namespace {
const LinkedBackend kSimBackend{"sim", "Bullet physics and the EGL renderer in lockstep", make_sim_backend};
}  // namespace

}  // namespace eyehand::rig
