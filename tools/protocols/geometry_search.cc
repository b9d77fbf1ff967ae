#include "tools/protocols/geometry_search.h"

#include "model/core/parallel_for.h"
#include "model/home_posture.h"
#include "model/kinematics.h"
#include "model/core/number_text.h"
#include "model/core/units.h"
#include "tools/protocols/draws.h"
#include "tools/protocols/hebbian_experiment.h"
#include "tools/protocols/paper_figures.h"
#include "tools/protocols/metrics.h"
#include "tools/protocols/trajectories.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

// Indices into q of the joints a candidate poses, checked against the model once.
struct PoseIndex {
  std::vector<int> arm;    // the home posture's joints, in the arm group's order
  int joint0 = -1, joint1 = -1, pan = -1, tilt = -1;
  int hand = -1, left = -1, right = -1;  // links
};

int q_of(const model::Kinematics& k, const std::string& name, const char* field) {
  const model::RobotModel& m = k.model();
  if (!m.has_joint(name))
    throw std::invalid_argument("geometry search: " + std::string(field) + " '" + name + "' is not a joint of " +
                                m.source_file.string());
  const int q = k.q_index(m.joint_index(name));
  if (q < 0) throw std::invalid_argument("geometry search: " + std::string(field) + " '" + name + "' is fixed");
  return q;
}

int link_of(const model::RobotModel& m, const std::string& name, const char* field) {
  if (!m.has_link(name))
    throw std::invalid_argument("geometry search: " + std::string(field) + " '" + name + "' is not a link of " +
                                m.source_file.string());
  return m.link_index(name);
}

PoseIndex pose_index(const model::Kinematics& k, const GeometrySearchConfig& c) {
  PoseIndex p;
  const auto& names = c.arm_joints;
  if (c.joints.home.size() != names.size())
    throw std::invalid_argument("geometry search: joints.home has " + std::to_string(c.joints.home.size()) +
                                " angles, the arm " + std::to_string(names.size()) + " joints");
  for (const auto& name : names) p.arm.push_back(q_of(k, name, "home"));
  p.joint0 = q_of(k, c.joints.joint0, "joint0");
  p.joint1 = q_of(k, c.joints.joint1, "joint1");
  p.pan = q_of(k, c.joints.pan_joint, "pan_joint");
  p.tilt = q_of(k, c.joints.tilt_joint, "tilt_joint");
  p.hand = link_of(k.model(), c.hand_link, "hand_link");
  p.left = link_of(k.model(), c.left_frame, "left_frame");
  p.right = link_of(k.model(), c.right_frame, "right_frame");
  return p;
}

// q at home with the candidate's held joints; experiment and head joints 0.
Eigen::VectorXd home_q(const model::Kinematics& k, const PoseIndex& p, const GeometrySearchConfig& c,
                       const HeldJoints& held) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(k.dof());
  for (std::size_t i = 0; i < p.arm.size(); ++i) q[p.arm[i]] = c.joints.home[i];
  for (const auto& [name, angle] : held) q[q_of(k, name, "held joint")] = angle;
  return q;
}

struct EyePixels {
  Eigen::Vector2d left, right;
  Eigen::Vector3d led;    // the hand LED's world position (m)
  bool in_front = false;  // the point is in front of both eyes
};

EyePixels eye_pixels_at(const model::Kinematics& k, const PoseIndex& p, const rig::StereoSpec& cam,
                  const Eigen::VectorXd& q) {
  const auto poses = k.link_poses(q);
  EyePixels out;
  out.led = poses[p.hand].translation();
  out.in_front = true;
  for (auto [link, pixel] : {std::pair{p.left, &out.left}, std::pair{p.right, &out.right}}) {
    const Eigen::Vector3d c = poses[link].inverse() * out.led;
    if (!(c.z() > 1e-3)) out.in_front = false;
    *pixel = {cam.cx + cam.fx * c.x() / c.z(), cam.cy + cam.fy * c.y() / c.z()};
  }
  return out;
}

// The cyclopean image position (mean of both eyes, relative to the principal point) the
// head's fixation drives to zero.
Eigen::Vector2d cyclopean(const EyePixels& e, const rig::StereoSpec& cam) {
  return 0.5 * (e.left + e.right) - Eigen::Vector2d(cam.cx, cam.cy);
}

// Newton's method on (pan, tilt) with a numerical Jacobian: the exact fixation the
// head's servo loop approaches. False when it does not converge or leaves the limits.
bool fixate(const model::Kinematics& k, const PoseIndex& p, const rig::StereoSpec& cam, Eigen::VectorXd& q) {
  const double h = 1e-6;
  for (int it = 0; it < 30; ++it) {
    const EyePixels e = eye_pixels_at(k, p, cam, q);
    if (!e.in_front) return false;
    const Eigen::Vector2d r = cyclopean(e, cam);
    if (r.norm() < 1e-9) break;
    Eigen::Matrix2d j;
    for (int a = 0; a < 2; ++a) {
      Eigen::VectorXd qh = q;
      qh[a == 0 ? p.pan : p.tilt] += h;
      j.col(a) = (cyclopean(eye_pixels_at(k, p, cam, qh), cam) - r) / h;
    }
    const Eigen::Vector2d step = j.colPivHouseholderQr().solve(-r);
    if (!step.allFinite()) return false;
    q[p.pan] += std::clamp(step[0], -0.3, 0.3);
    q[p.tilt] += std::clamp(step[1], -0.3, 0.3);
  }
  const EyePixels e = eye_pixels_at(k, p, cam, q);
  const auto& lo = k.lower_limits();
  const auto& hi = k.upper_limits();
  return e.in_front && cyclopean(e, cam).norm() < 1e-6 && q[p.pan] >= lo[p.pan] && q[p.pan] <= hi[p.pan] &&
         q[p.tilt] >= lo[p.tilt] && q[p.tilt] <= hi[p.tilt];
}

// Yaw (rad about world z) that turns the head's pan-zero line of sight toward `point`.
double facing_yaw(const model::RobotModel& model, const std::string& head_mount, const Eigen::Vector3d& head,
                  const Eigen::Vector3d& point, int cyclopean_link) {
  const model::Kinematics k(std::make_shared<model::RobotModel>(model));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  const model::Joint& post = model.joint(head_mount);
  const Eigen::Isometry3d world_T_post = poses[post.child_link];
  // The line of sight (optical z) at pan = tilt = 0, in the post's frame; its heading.
  const Eigen::Vector3d sight = world_T_post.linear().transpose() * poses[cyclopean_link].linear().col(2);
  const Eigen::Vector3d to = point - head;
  return std::atan2(to.y(), to.x()) - std::atan2(sight.y(), sight.x());
}

}  // namespace

std::string GeometryCandidate::label() const {
  std::string s = "head (" + fixed_number(head.x(), 2) + ", " + fixed_number(head.y(), 2) + ", " + fixed_number(head.z(), 2) + ") m";
  if (std::isfinite(yaw)) s += " yaw " + fixed_number(yaw * kDegPerRad, 1) + " deg";
  for (const auto& [name, angle] : held) s += ", " + name + " " + fixed_number(angle * kDegPerRad, 0) + " deg";
  return s;
}

void GeometrySearchConfig::validate() const {
  if (candidates.empty()) throw std::invalid_argument("geometry search: no candidates");
  for (const auto& c : candidates) {
    if (!c.head.allFinite()) throw std::invalid_argument("geometry search: a candidate's head position is not finite");
    for (const auto& [name, angle] : c.held)
      if (!std::isfinite(angle)) throw std::invalid_argument("geometry search: held joint " + name + " is not finite");
  }
  joints.validate();
  if (joints.home.empty()) throw std::invalid_argument("geometry search: joints.home is empty");
  train.validate();
  validation.validate();
  if (validation_seeds.empty()) throw std::invalid_argument("geometry search: no validation seeds");
  for (int k = 0; k < replicates(); ++k) {
    require_selection_draw(validation_seeds[k], "geometry search");
    require_run_seed(train_protocol(k).seed, "geometry search: training seed");
  }
  if (!(led_clearance_m >= 0)) throw std::invalid_argument("geometry search: led_clearance_m must be >= 0");
  if (!std::isfinite(table_top_m)) throw std::invalid_argument("geometry search: table_top_m is not finite");
  if (!(table_half_extent_m.array() >= 0).all() || !(post_clearance_m >= 0) || !(min_hand_distance_m >= 0))
    throw std::invalid_argument("geometry search: the table's extent and the clearances must be >= 0");
  if (jobs < 1) throw std::invalid_argument("geometry search: jobs must be positive");
  network.validate();
  sweep_options.validate();
}

Stage2Protocol GeometrySearchConfig::train_protocol(int k) const {
  Stage2Protocol p = train;
  p.seed = train.seed + static_cast<std::uint64_t>(k);
  return p;
}

Stage2Protocol GeometrySearchConfig::validation_protocol(int k) const {
  Stage2Protocol p = validation;
  p.seed = validation_seeds.at(static_cast<std::size_t>(k));
  return p;
}

model::RobotModel place_head(const model::RobotModel& model, const std::string& head_mount,
                             const std::string& optical_frame, const Eigen::Vector3d& head, double yaw) {
  if (!model.has_joint(head_mount))
    throw std::invalid_argument("geometry search: head_mount '" + head_mount + "' is not a joint of " +
                                model.source_file.string());
  model::RobotModel placed = model;
  model::Joint& post = placed.joints[placed.joint_index(head_mount)];
  if (post.movable()) throw std::invalid_argument("geometry search: head_mount '" + head_mount + "' moves");
  // The cyclopean centre in the post's frame, from the unchanged model at q = 0; the
  // post's parent is taken as fixed to the world.
  const model::Kinematics k(std::make_shared<model::RobotModel>(model));
  const auto poses = k.link_poses(Eigen::VectorXd::Zero(k.dof()));
  const Eigen::Isometry3d world_T_parent = poses[post.parent_link];
  const Eigen::Isometry3d world_T_post = poses[post.child_link];
  if (!model.has_link(optical_frame))
    throw std::invalid_argument("geometry search: optical_frame '" + optical_frame + "' is not a link of " +
                                model.source_file.string());
  const int optical = model.link_index(optical_frame);
  const Eigen::Vector3d centre_in_post = world_T_post.inverse() * poses[optical].translation();
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d new_world_T_post = Eigen::Isometry3d::Identity();
  new_world_T_post.linear() = rotation;
  new_world_T_post.translation() = head - rotation * centre_in_post;
  post.origin = world_T_parent.inverse() * new_world_T_post;
  return placed;
}

void geometry_config_from_roles(GeometrySearchConfig& config, const RigRoles& roles, rig::Rig& rig) {
  const rig::ExperimentRoles& r = roles.named;
  config.joints = roles.joints;
  config.arm_joints = roles.arm_group_joints;
  config.hand_link = r.marker_link;
  if (r.head_mount.empty()) r.fail("gaze", "mount", "missing: the geometry search moves the head by the fixed joint that stands it");
  if (r.optical_frame.empty()) r.fail("gaze", "optical_frame", "missing: the geometry search places the cyclopean optical frame");
  config.head_mount = r.head_mount;
  config.optical_frame = r.optical_frame;
  rig::GroundTruth* truth = rig.ground_truth();
  if (!truth) throw std::invalid_argument("geometry search: the rig has no ground truth to name its eyes' optical frames");
  config.left_frame = truth->left_camera_frame();
  config.right_frame = truth->right_camera_frame();
}

GeometrySamples geometry_samples(const model::RobotModel& model, const rig::StereoSpec& camera,
                                 const GeometryCandidate& candidate, const Stage2Protocol& protocol,
                                 const GeometrySearchConfig& config) {
  GeometrySamples out;
  // The candidate's yaw, or the one facing the hand at the middle of the origin range.
  double yaw = candidate.yaw;
  if (!std::isfinite(yaw)) {
    const model::Kinematics k0(std::make_shared<model::RobotModel>(model));
    const PoseIndex p0 = pose_index(k0, config);
    Eigen::VectorXd q = home_q(k0, p0, config, candidate.held);
    q[p0.joint0] = 0.5 * (protocol.lower[0] + protocol.upper[0]);
    q[p0.joint1] = 0.5 * (protocol.lower[1] + protocol.upper[1]);
    const Eigen::Vector3d middle = k0.link_poses(q)[p0.hand].translation();
    yaw = facing_yaw(model, config.head_mount, candidate.head, middle, link_of(model, config.optical_frame, "optical_frame"));
  }
  out.head_yaw = yaw;
  auto placed = std::make_shared<model::RobotModel>(place_head(model, config.head_mount, config.optical_frame, candidate.head, yaw));
  const model::Kinematics k(placed);
  const PoseIndex p = pose_index(k, config);
  const Eigen::VectorXd home = home_q(k, p, config, candidate.held);

  SampleSet& s = out.samples;
  s.sensory_names = {"dy_px", "dx_left_px", "dx_right_px"};
  s.motor_names = {"djoint0_rad", "djoint1_rad"};
  s.reserve(protocol.origins * protocol.samples_per_origin);
  out.min_led_height_m = out.min_hand_distance_m = std::numeric_limits<double>::infinity();
  auto note = [&out](std::string problem) {
    if (out.problem.empty()) out.problem = std::move(problem);
  };
  // The post's foot: on the floor or above it (a post standing on something), never under it.
  const double foot =
      k.link_poses(Eigen::VectorXd::Zero(k.dof()))[placed->joint(config.head_mount).child_link].translation().z();
  if (foot < -1e-9) note("the head's post would reach " + fixed_number(-foot * 100, 0) + " cm below the floor");
  const Eigen::Vector2d post = candidate.head.head<2>().cwiseAbs();
  if ((post.array() < (config.table_half_extent_m.array() + config.post_clearance_m)).all())
    note("the head's post stands on the table");
  // `e` holds the LED's world position from the same kinematics: no second pass.
  auto check = [&](const EyePixels& e) {
    const Eigen::Vector3d& led = e.led;
    const double distance = (led - candidate.head).norm();
    out.min_hand_distance_m = std::min(out.min_hand_distance_m, distance);
    if (distance < config.min_hand_distance_m)
      note("the hand comes within " + fixed_number(distance, 2) + " m of the cameras");
    const double height = led.z() - config.table_top_m;
    out.min_led_height_m = std::min(out.min_led_height_m, height);
    if (height < config.led_clearance_m) note("the hand LED comes within " + fixed_number(height * 100, 1) + " cm of the table top");
    for (const Eigen::Vector2d& px : {e.left, e.right}) {
      const Eigen::Vector2d off = px - Eigen::Vector2d(camera.cx, camera.cy);
      out.max_image_offset_px = std::max(out.max_image_offset_px, off.cwiseAbs().maxCoeff());
      if (px.x() < 0 || px.y() < 0 || px.x() > camera.width - 1 || px.y() > camera.height - 1)
        note("the hand LED leaves an image");
    }
  };
  // collect_stage2's draws (Stage2Draws): the origins, and each origin's walk (the even walk
  // by default) around it. With exact kinematics the arm is where it is commanded, so the
  // even walk's drawn start needs no unsampled move: the head keeps the origin's fixation.
  Stage2Draws draws(protocol);
  for (int o = 0; o < protocol.origins; ++o) {
    const Eigen::Vector2d q0 = draws.next_origin();
    Eigen::VectorXd q = home;
    q[p.joint0] = q0[0];
    q[p.joint1] = q0[1];
    s.origins.push_back(q0);
    if (!fixate(k, p, camera, q)) {
      note("the head cannot fixate the hand at origin (" + fixed_number(q0[0] * kDegPerRad, 1) + ", " + fixed_number(q0[1] * kDegPerRad, 1) +
           ") deg within its limits");
      continue;
    }
    out.max_tilt = std::max(out.max_tilt, std::abs(q[p.tilt]));
    const EyePixels origin = eye_pixels_at(k, p, camera, q);
    check(origin);
    Stage2Motion motion = draws.walk(o, q0);
    for (int t = 0; t < protocol.samples_per_origin; ++t) {
      const Eigen::Vector2d qt = motion.next();
      q[p.joint0] = qt[0];
      q[p.joint1] = qt[1];
      const EyePixels e = eye_pixels_at(k, p, camera, q);
      if (!e.in_front) {
        note("the hand LED goes behind a camera");
        continue;
      }
      check(e);
      s.add(pixel_differences(e.left, e.right, origin.left, origin.right), qt - q0, t, o);
    }
  }
  s.shrink();
  return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> hand_pixels(const model::RobotModel& placed, const rig::StereoSpec& camera,
                                                        const GeometrySearchConfig& config, const HeldJoints& held,
                                                        const Eigen::Vector2d& arm, const Eigen::Vector2d& head) {
  const model::Kinematics k(std::make_shared<model::RobotModel>(placed));
  const PoseIndex p = pose_index(k, config);
  Eigen::VectorXd q = home_q(k, p, config, held);
  q[p.joint0] = arm[0];
  q[p.joint1] = arm[1];
  q[p.pan] = head[0];
  q[p.tilt] = head[1];
  const EyePixels e = eye_pixels_at(k, p, camera, q);
  return {e.left, e.right};
}

GeometryPoses geometry_poses(const model::RobotModel& model, const rig::StereoSpec& camera,
                             const GeometryCandidate& candidate, const GeometrySearchConfig& config, int count) {
  const GeometrySamples g = geometry_samples(model, camera, candidate, config.validation_protocol(0), config);
  GeometryPoses out{place_head(model, config.head_mount, config.optical_frame, candidate.head, g.head_yaw), {}};
  const model::Kinematics k(std::make_shared<model::RobotModel>(out.model));
  const PoseIndex p = pose_index(k, config);
  const Eigen::VectorXd home = home_q(k, p, config, candidate.held);
  const int n = g.samples.size();
  for (int i = 0; i < count && n > 0; ++i) {
    const int row = static_cast<int>((static_cast<long>(i) * n) / count);
    const int o = g.samples.group[row];
    Eigen::VectorXd q = home;
    q[p.joint0] = g.samples.origins[o][0];
    q[p.joint1] = g.samples.origins[o][1];
    if (!fixate(k, p, camera, q)) continue;
    // Even poses: the origin itself; odd ones: the sample's offset with the head held.
    if (i % 2 == 1) {
      q[p.joint0] += g.samples.motor(row, 0);
      q[p.joint1] += g.samples.motor(row, 1);
    }
    const EyePixels e = eye_pixels_at(k, p, camera, q);
    out.poses.push_back({q, e.left, e.right});
  }
  return out;
}

namespace {

GeometryResult evaluate(const model::RobotModel& model, const rig::StereoSpec& camera,
                        const GeometryCandidate& candidate, const GeometrySearchConfig& config) {
  GeometryResult r;
  r.candidate = candidate;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = config.replicates();
  std::vector<GeometrySamples> train(n), validation(n);
  r.min_led_height_m = r.min_hand_distance_m = std::numeric_limits<double>::infinity();
  bool few = false;
  for (int k = 0; k < n; ++k) {
    train[k] = geometry_samples(model, camera, candidate, config.train_protocol(k), config);
    validation[k] = geometry_samples(model, camera, candidate, config.validation_protocol(k), config);
    for (const GeometrySamples* g : {&train[k], &validation[k]}) {
      if (r.problem.empty()) r.problem = g->problem;
      r.min_led_height_m = std::min(r.min_led_height_m, g->min_led_height_m);
      r.max_tilt = std::max(r.max_tilt, g->max_tilt);
      r.max_image_offset_px = std::max(r.max_image_offset_px, g->max_image_offset_px);
      r.min_hand_distance_m = std::min(r.min_hand_distance_m, g->min_hand_distance_m);
      few = few || g->samples.size() < 10;
    }
  }
  r.head_yaw = train[0].head_yaw;
  if (few) {
    if (r.problem.empty()) r.problem = "too few samples";
    return r;
  }
  r.floor = r.floor_per_origin = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const AffineFitResidual floor = affine_fit_residual(train[k].samples.sensory, train[k].samples.motor, train[k].samples.group);
    r.floor += floor.global / n;
    r.floor_per_origin += floor.per_group / n;
  }
  if (!r.problem.empty()) {  // no network for a geometry a real run could not use
    r.rmse = r.wrong_direction = Eigen::Vector2d::Constant(nan);
    return r;
  }
  const double offset = config.train.motion.max_offset;
  const auto range =
      learner::LinearScaler::from_range(Eigen::Vector2d::Constant(-offset), Eigen::Vector2d::Constant(offset));
  r.rmse = r.wrong_direction = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    learner::HebbianConfig network = config.network;
    network.seed += static_cast<std::uint64_t>(k);
    learner::SweepOptions sweep = config.sweep_options;
    sweep.seed += static_cast<std::uint64_t>(k);
    const AllocationResult net = train_allocation(train[k].samples, network, learner::Allocation::histogram_equalised,
                                                  config.sweep, sweep, range);
    const Eigen::MatrixXd predicted = net.network->predict_rows(validation[k].samples.sensory);
    const Eigen::Vector2d e = rmse(predicted, validation[k].samples.motor);
    r.rmse_per_seed.push_back(e);
    r.score_per_seed.push_back(std::max(e[0] * kDegPerRad / kPaperStage2RmseDeg[0], e[1] * kDegPerRad / kPaperStage2RmseDeg[1]));
    r.rmse += e / n;
    r.wrong_direction +=
        wrong_direction_ratio(predicted, validation[k].samples.motor, config.wrong_direction_threshold) / n;
    if (k == 0) {
      const learner::HebbianConfig& used = net.network->shape().config;
      r.sigma = used.sigma;
      r.eta = used.eta;
      r.training_weight = used.training_weight;
    }
  }
  return r;
}

}  // namespace

std::vector<GeometryResult> search_geometry(const model::RobotModel& model, const rig::StereoSpec& camera,
                                            const GeometrySearchConfig& config,
                                            const std::function<void(long, long)>& progress) {
  config.validate();
  camera.validate();
  const long total = static_cast<long>(config.candidates.size());
  std::vector<GeometryResult> results(config.candidates.size());
  long done = 0;
  std::mutex lock;
  // Each candidate is a pure function of the model and the config: the order in which
  // workers take them changes nothing in the results.
  parallel_for(config.candidates.size(), static_cast<std::size_t>(std::max(1, config.jobs)), [&](std::size_t i) {
    results[i] = evaluate(model, camera, config.candidates[i], config);
    std::lock_guard<std::mutex> guard(lock);
    ++done;
    if (progress) progress(done, total);
  });
  return results;
}

}  // namespace eyehand::protocols
