// Choosing the rig's geometry by measurement: where the head stands and where the arm
// holds the joints the experiments do not move decide how well stage 2 can work at all.
// Stage 2 sees no posture, only the hand's pixel motion (dy, dx_left, dx_right) for a
// joint change, so its accuracy is bounded by how much that motion's mapping varies over
// the workspace. For each candidate geometry this builds stage-2 samples by exact
// kinematics and an ideal pinhole (the head fixating the hand at each origin exactly),
// then measures the best single affine map's error (the floor any one map keeps) and the
// paper's network trained and scored on them, and what hurts a real run: the hand below
// the table top, the LED leaving an image, the head out of its tilt range.
//
// The search is a selection: it scores every candidate on validation draws only
// (tools/protocols/draws.h), several of them, one training draw each, so that the choice
// among candidates within the seeds' noise can follow a stated rule (geometry_report.h).
#pragma once

#include "learner/hebbian_network.h"
#include "learner/hebbian_sweep.h"
#include "model/robot_model.h"
#include "rig/stereo_camera.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/hand_eye_protocols.h"
#include "tools/protocols/hebbian_samples.h"

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::protocols {

// Joint name and angle (rad) for the arm joints a candidate holds differently from the
// home posture.
using HeldJoints = std::vector<std::pair<std::string, double>>;

struct GeometryCandidate {
  // World position (m) of the head's cyclopean optical centre at pan = tilt = 0 (the
  // point both head axes pass through on our pan-tilt unit). The head post is moved so
  // that it lands there, turned by `yaw` about world z, or (NaN) to face the hand at the
  // middle of the stage-2 range.
  Eigen::Vector3d head{1.0, 1.0, 1.55};
  double yaw = std::numeric_limits<double>::quiet_NaN();
  HeldJoints held;
  std::string label() const;  // "head (1.40, 1.40, 1.60) m, arm_joint_5 0 deg"
};

struct GeometrySearchConfig {
  std::vector<GeometryCandidate> candidates;
  ExperimentJoints joints;      // which joints stage 2 moves, the home posture
  // Origins, samples per origin, range, offsets; replicate k trains on train.seed + k (a
  // training seed: below 2^62).
  Stage2Protocol train;
  // The samples each candidate is scored on: the same with its own origin count; replicate
  // k draws them from validation_seeds[k] (validation.seed is not used). Every one must be a
  // validation draw (require_selection_draw): never a test set's.
  Stage2Protocol validation;
  std::vector<std::uint64_t> validation_seeds;
  // Replicate k's training protocol, network and sweep seeds (train.seed + k, ...).
  Stage2Protocol train_protocol(int k) const;
  Stage2Protocol validation_protocol(int k) const;
  int replicates() const { return static_cast<int>(validation_seeds.size()); }
  // From the rig's roles (geometry_config_from_roles): the arm group's joints (the order
  // of joints.home), the fixed joint placing the head, the hand marker, the cyclopean and
  // the two eyes' optical frames.
  std::vector<std::string> arm_joints;
  std::string head_mount;
  std::string hand_link;
  std::string optical_frame;
  std::string left_frame, right_frame;
  double led_clearance_m = 0.03;   // the LED centre at least this far above the table top
  // Our rig's table (assets/urdf/eyehand_rig.urdf): top at z = table_top_m, centred on
  // the world origin. The head's post must stand clear of it (post_clearance_m around
  // the top's edge) and the cameras at least min_hand_distance_m from the hand: nearer,
  // the arm's links come between the cameras and the LED (the renderer check shows it).
  double table_top_m = 0.75;
  Eigen::Vector2d table_half_extent_m{0.6, 0.4};
  double post_clearance_m = 0.15;
  double min_hand_distance_m = 0.5;
  learner::HebbianConfig network;  // the experiments' network, HE allocation
  bool sweep = true;               // sigma/eta/C from the training-data sweep, as reproduce does
  learner::SweepOptions sweep_options;
  double wrong_direction_threshold = 0.5 * M_PI / 180.0;
  int jobs = 1;                    // candidates evaluated in parallel; results do not depend on it
  void validate() const;           // throws std::invalid_argument naming the field
};

struct GeometryResult {
  GeometryCandidate candidate;
  double head_yaw = 0.0;  // rad: the head post's yaw that faces the workspace
  // Empty when every sample is usable; else why not (the first problem found).
  std::string problem;
  double min_led_height_m = 0.0;   // over every sample, above the table top
  double min_hand_distance_m = 0;  // nearest the hand LED came to the cameras' centre
  double max_tilt = 0.0;           // |tilt| (rad) the fixations needed
  double max_image_offset_px = 0;  // farthest the hand got from an image centre
  Eigen::Vector2d floor{0, 0};     // RMSE (rad) of the best single affine map, training samples
  Eigen::Vector2d floor_per_origin{0, 0};  // the same with one map per origin
  // The paper's HE network on the validation samples (rad), and the fraction of them with
  // the wrong direction: means over the replicates; NaN for an unusable candidate, which is
  // not trained.
  Eigen::Vector2d rmse{0, 0};
  Eigen::Vector2d wrong_direction{0, 0};
  // Per replicate (one per validation seed): the RMSE (rad) and the score, the larger of
  // the two joints' RMSE over the paper's (geometry_report.h: paper_ratio is their mean).
  std::vector<Eigen::Vector2d> rmse_per_seed;
  std::vector<double> score_per_seed;
  double sigma = 0, eta = 0, training_weight = 0;  // the network's (swept) parameters, replicate 0
  bool usable() const { return problem.empty(); }
};

// The stage-2 samples of one candidate by exact kinematics: stamp = sample index, group =
// origin. Throws std::invalid_argument naming the joint or link the model lacks.
struct GeometrySamples {
  SampleSet samples;
  double head_yaw = 0.0;
  std::string problem;
  double min_led_height_m = 0.0, max_tilt = 0.0, max_image_offset_px = 0.0, min_hand_distance_m = 0.0;
};
GeometrySamples geometry_samples(const model::RobotModel& model, const rig::StereoSpec& camera,
                                 const GeometryCandidate& candidate, const Stage2Protocol& protocol,
                                 const GeometrySearchConfig& config);

// The model with the head moved so that `optical_frame` is at `candidate.head` at q = 0,
// and turned by `yaw` about world z.
model::RobotModel place_head(const model::RobotModel& model, const std::string& head_mount,
                             const std::string& optical_frame, const Eigen::Vector3d& head, double yaw);

// The search's joints and frames from a rig's roles: the arm group, the head's mount
// (experiments.gaze.mount), the hand marker, the optical frames (the rig's ground truth
// names the eyes'). Throws rig::ConfigError naming experiments.gaze.KEY when the roles
// name no mount or optical frame.
void geometry_config_from_roles(GeometrySearchConfig& config, const RigRoles& roles, rig::Rig& rig);

// Every candidate measured, in the candidates' order. `progress` (done, total) is called
// after each candidate, under a lock when jobs > 1; it may be empty.
std::vector<GeometryResult> search_geometry(const model::RobotModel& model, const rig::StereoSpec& camera,
                                            const GeometrySearchConfig& config,
                                            const std::function<void(long, long)>& progress = {});

// The hand LED's image position (px) in the left and right eye of `placed` (a model
// from place_head, or the rig's own) with the stage-2 joints at `arm` and the head at
// (pan, tilt) = `head` (rad), the other arm joints at home with `held`.
std::pair<Eigen::Vector2d, Eigen::Vector2d> hand_pixels(const model::RobotModel& placed, const rig::StereoSpec& camera,
                                                        const GeometrySearchConfig& config, const HeldJoints& held,
                                                        const Eigen::Vector2d& arm, const Eigen::Vector2d& head);

// One posture of a candidate: every movable joint of the placed model (arm at home with
// the candidate's held joints and the stage-2 joints, head fixating the hand) and where
// the kinematics project the hand LED in each eye (px). What a renderer check draws.
struct GeometryPose {
  Eigen::VectorXd q;
  Eigen::Vector2d left{0, 0}, right{0, 0};
};

// The placed model, and `count` poses spread over the first validation draw's samples
// (each an origin or an offset from it).
struct GeometryPoses {
  model::RobotModel model;
  std::vector<GeometryPose> poses;
};
GeometryPoses geometry_poses(const model::RobotModel& model, const rig::StereoSpec& camera,
                             const GeometryCandidate& candidate, const GeometrySearchConfig& config, int count);

}  // namespace eyehand::protocols
