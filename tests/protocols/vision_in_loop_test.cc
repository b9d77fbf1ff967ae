// Vision with physics in the loop: the simulated rig (Bullet physics, headless EGL
// renderer) driven through the rig interface and HandEyeLoop, checked against the
// simulator's ground truth (link poses) and the rig's own kinematics. Most tests run on the
// head in front of the arm and on the default rig (VisionInLoopOnRigs); those whose
// targets and occlusions are placed for the head in front run on it alone.
#include "rig/load.h"
#include "model/home_posture.h"
#include "model/kinematics.h"
#include "model/robot_model.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tracking.h"
#include "tools/protocols/trajectories.h"
#include "model/core/units.h"
#include "tests/assets.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <random>
#include <string>

namespace eyehand::protocols {
namespace {

// The experiment range (assets/README.md): joint 0 = arm_joint_2, joint 1 = arm_joint_4.
const Eigen::Vector2d kLower{-40 * kRadPerDeg, 45 * kRadPerDeg};
const Eigen::Vector2d kUpper{30 * kRadPerDeg, 95 * kRadPerDeg};
const Eigen::Vector2d kMiddle{-5 * kRadPerDeg, 70 * kRadPerDeg};
// Upper arm straight up, forearm straight: the arm is a vertical pole behind the
// workspace as the head sees it, so it hides no target placed in the workspace.
const Eigen::Vector2d kArmParked{-90 * kRadPerDeg, 0.0};
// Head posture from which every static-target trial starts: the middle of the
// workspace's tilt range, looking straight ahead in pan.
const Eigen::Vector2d kStartHead{0.0, -16 * kRadPerDeg};

// The hand LED's world position at an experiment joint pair with the other arm joints
// at home, from the rig URDF's kinematics (independent of the renderer and of vision).
class HandKinematics {
 public:
  HandKinematics() : kinematics_(load(test::kRigUrdf)), model_(kinematics_.model()) {
    q_home_ = Eigen::VectorXd::Zero(kinematics_.dof());
    for (const auto& [joint, q] : model::home_posture()) set(joint, q);
  }
  Eigen::Vector3d hand_led(const Eigen::Vector2d& joints) const {
    Eigen::VectorXd q = q_home_;
    q[index("arm_joint_2")] = joints[0];
    q[index("arm_joint_4")] = joints[1];
    return kinematics_.link_pose(q, model_.link_index("hand_led")).translation();
  }

 private:
  static std::shared_ptr<const model::RobotModel> load(const std::string& file) {
    model::ModelLoadOptions options;
    options.load_meshes = false;
    return std::make_shared<const model::RobotModel>(model::load_urdf(file, options));
  }
  int index(const std::string& joint) const { return kinematics_.q_index(model_.joint_index(joint)); }
  void set(const std::string& joint, double value) { q_home_[index(joint)] = value; }
  model::Kinematics kinematics_;
  const model::RobotModel& model_;
  Eigen::VectorXd q_home_;
};

const std::string kHeadInFrontRig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim_head_in_front.yaml";

// A rig the loop is tested on, with the span of hand depths from its cameras that the
// triangulation test must cover (nearest below, farthest above; m).
struct RigCase {
  std::string name, file;
  double nearest_below, farthest_above;
};
// The head in front of the arm (the URDF's own placement): there the hand passes within
// 0.6 m of the cameras, the nearest and largest disparities any rig file gives.
const RigCase kHeadInFront{"head_in_front", kHeadInFrontRig, 0.65, 0.9};
// The default rig: its head stands 1.3 to 1.7 m from the hand.
const RigCase kDefaultRig{"default_rig", test::kSimRig, 1.4, 1.6};

class VisionInLoop : public ::testing::Test {
 protected:
  // The tests on this fixture run on the head in front of the arm: their targets, start
  // postures and occlusions are placed for it. Those on VisionInLoopOnRigs run on each rig.
  virtual RigCase rig_case() const { return kHeadInFront; }
  virtual std::string rig_file() { return rig_case().file; }
  void SetUp() override {
    rig_ = rig::open_rig(rig_file());
    rig_->activate();
    truth_ = rig_->ground_truth();
    target_ = rig_->target_placer();
    ASSERT_NE(truth_, nullptr);
    ASSERT_NE(target_, nullptr);
    ASSERT_TRUE(target_->hide());
    loop_.emplace(*rig_, experiment_hand_eye_config());
    spec_ = rig_->stereo().spec();
  }

  Eigen::Isometry3d pose(const std::string& link) const {
    Eigen::Isometry3d world_T_link;
    const rig::Status s = truth_->link_pose(link, world_T_link);
    EXPECT_TRUE(s) << s;
    return world_T_link;
  }
  // A world point in the cyclopean camera frame (x right, y down, z forward), m.
  Eigen::Vector3d in_cyclopean(const Eigen::Vector3d& world) const {
    return pose("camera_optical_frame").inverse() * world;
  }
  Eigen::Vector3d hand_led_world() const { return pose("hand_led").translation(); }
  // Pinhole projection (px) of a world point into one eye; nullopt behind the eye.
  std::optional<Eigen::Vector2d> project(const std::string& frame, const Eigen::Vector3d& world) const {
    const Eigen::Vector3d p = pose(frame).inverse() * world;
    if (p.z() <= 0.05) return std::nullopt;
    return Eigen::Vector2d(spec_.fx * p.x() / p.z() + spec_.cx, spec_.fy * p.y() / p.z() + spec_.cy);
  }
  bool in_image(const std::optional<Eigen::Vector2d>& px, double margin) const {
    return px && px->x() >= margin && px->x() <= spec_.width - 1 - margin && px->y() >= margin &&
           px->y() <= spec_.height - 1 - margin;
  }
  bool in_both_images(const Eigen::Vector3d& world, double margin) const {
    return in_image(project(truth_->left_camera_frame(), world), margin) &&
           in_image(project(truth_->right_camera_frame(), world), margin);
  }

  // Ticks until the arm is at `q` and the head at `head` (or, when following an LED,
  // that LED fixated), `hold` ticks in a row; returns the last view.
  TickView settle(const Eigen::Vector2d& q, std::optional<Eigen::Vector2d> head, int max_ticks, int hold = 3) {
    loop_->command_arm(q);
    if (head) loop_->command_head(*head);
    TickView view;
    int good = 0;
    for (int t = 0; t < max_ticks && good < hold; ++t) {
      view = loop_->tick();
      const bool arm_there = (view.arm - q).cwiseAbs().maxCoeff() < 0.003;
      const bool head_there = head ? (view.head - *head).cwiseAbs().maxCoeff() < 0.001 : view.fixation.fixated;
      good = arm_there && head_there ? good + 1 : 0;
    }
    return view;
  }

  // The target behind the hand LED along the cyclopean line of sight, shifted sideways
  // so that more or less of it shows beside the hand LED. The hand LED in front must stay
  // right; the target must be explicit (a position when seen, NaN when not) and, when
  // `strict`, within 2 % of depth when triangulated.
  void partial_occlusions(bool strict) {
    loop_->follow(vision::Led::kRed);
    TickView view = settle(kMiddle, std::nullopt, 120);
    ASSERT_TRUE(view.fixation.fixated);
    loop_->follow(std::nullopt);
    loop_->command_head(view.head);
    const Eigen::Isometry3d camera = pose("camera_optical_frame");
    double worst = 0.0;
    int triangulated = 0, cases = 0, flagged = 0;
    for (double depth : {0.03, 0.06, 0.12}) {
      for (double lateral : {0.0, 0.012, 0.02}) {
        SCOPED_TRACE("behind " + std::to_string(depth) + " m, beside " + std::to_string(lateral) + " m");
        const Eigen::Vector3d hand = hand_led_world();
        const Eigen::Vector3d target = hand + depth * (hand - camera.translation()).normalized() +
                                       camera.linear() * Eigen::Vector3d(lateral, 0.0, 0.0);
        ASSERT_TRUE(target_->place(target));
        view = loop_->tick();
        ++cases;
        ASSERT_TRUE(view.red_point.valid());
        EXPECT_LT(relative_error(view.red_point, in_cyclopean(hand_led_world())), 0.02);
        for (const vision::LedObservation* o : {&view.blue.left, &view.blue.right}) {
          EXPECT_EQ(o->seen, o->pixel.allFinite());
        }
        const bool partial = view.blue_point.status == vision::TriangulationStatus::kPartlyHidden;
        EXPECT_EQ(view.blue_point.valid() || partial, view.blue.seen_by_both());
        if (partial) {
          ++flagged;
          EXPECT_TRUE(view.blue_point.position_m.array().isNaN().all()) << "a partly hidden LED carries no position";
        }
        if (!view.blue_point.valid()) continue;
        ++triangulated;
        const double e = relative_error(view.blue_point, in_cyclopean(target));
        worst = std::max(worst, e);
        if (strict) {
          EXPECT_LT(e, 0.02);
        }
      }
    }
    std::printf("partly hidden target: %d of %d cases triangulated, %d flagged partly hidden, worst error %.1f %% of depth\n",
                triangulated, cases, flagged, 100 * worst);
    if (strict) {
      EXPECT_GT(flagged, 0) << "some of these cases hide part of the target";
    }
  }

  // |triangulated - truth| relative to the truth's depth.
  static double relative_error(const vision::StereoPoint& point, const Eigen::Vector3d& truth_cyclopean) {
    return (point.position_m - truth_cyclopean).norm() / truth_cyclopean.z();
  }

  std::unique_ptr<rig::Rig> rig_;
  std::optional<HandEyeLoop> loop_;
  rig::GroundTruth* truth_ = nullptr;
  rig::TargetPlacer* target_ = nullptr;
  rig::StereoSpec spec_;
};

void expect_not_seen(const vision::LedObservation& o, const char* what) {
  EXPECT_FALSE(o.seen) << what;
  EXPECT_TRUE(o.pixel.array().isNaN().all()) << what << ": a not-seen LED must carry no position";
}

// True when every segment from `eye` to the rim (and centre) of a sphere at `centre`
// with `radius`, as seen from the eye, passes through the box `half_size` around
// `box_centre` in the frame `world_T_box` (m): the box hides the sphere from that eye.
bool hidden_by_box(const Eigen::Vector3d& eye, const Eigen::Vector3d& centre, double radius,
                   const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& box_centre,
                   const Eigen::Vector3d& half_size) {
  const Eigen::Vector3d axis = (centre - eye).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const Eigen::Isometry3d box_T_world = world_T_box.inverse();
  auto segment_hits_box = [&](const Eigen::Vector3d& to) {
    const Eigen::Vector3d a = box_T_world * eye - box_centre, b = box_T_world * to - box_centre;
    double t0 = 0.0, t1 = 1.0;
    for (int i = 0; i < 3; ++i) {
      const double d = b[i] - a[i];
      if (std::abs(d) < 1e-12) {
        if (std::abs(a[i]) > half_size[i]) return false;
        continue;
      }
      double lo = (-half_size[i] - a[i]) / d, hi = (half_size[i] - a[i]) / d;
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
      if (t0 > t1) return false;
    }
    return t0 < 1.0;  // enters the box before reaching the point
  };
  if (!segment_hits_box(centre)) return false;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    if (!segment_hits_box(centre + radius * (std::cos(a) * u + std::sin(a) * v))) return false;
  }
  return true;
}

// The tests that hold on any rig whose head can see the hand's whole range.
class VisionInLoopOnRigs : public VisionInLoop, public ::testing::WithParamInterface<RigCase> {
 protected:
  RigCase rig_case() const override { return GetParam(); }
};

TEST_F(VisionInLoop, StaticTargetsAreFixatedWithin25Ticks) {
  const HandKinematics kinematics;
  loop_->follow(std::nullopt);
  settle(kArmParked, kStartHead, 150);

  // Random joint pairs of the experiment range whose hand position is in both images
  // from the start posture (the tilt range, 61 deg, exceeds the 38 deg vertical field).
  std::mt19937_64 rng(20);
  std::vector<Eigen::Vector3d> targets;
  int drawn = 0;
  while (targets.size() < 20 && drawn < 500) {
    ++drawn;
    const Eigen::Vector3d p = kinematics.hand_led(uniform_in_box(kLower, kUpper, rng));
    if (in_both_images(p, 20.0)) targets.push_back(p);
  }
  ASSERT_EQ(targets.size(), 20u) << "only " << targets.size() << " of " << drawn << " drawn targets are in view";

  int worst_ticks = 0;
  double worst_triangulation = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    SCOPED_TRACE("target " + std::to_string(k));
    ASSERT_TRUE(target_->hide());
    loop_->follow(std::nullopt);
    settle(kArmParked, kStartHead, 60);
    ASSERT_TRUE(target_->place(targets[k]));
    loop_->follow(vision::Led::kBlue);

    // Converged: the first tick from which the cyclopean error stays within tolerance
    // for three ticks in a row.
    int converged_at = -1, in_row = 0;
    for (int t = 1; t <= 28 && in_row < 3; ++t) {
      const Eigen::Vector3d truth = in_cyclopean(targets[k]);  // before the tick: the head may move
      const TickView view = loop_->tick();
      ASSERT_TRUE(view.blue.seen_by_both()) << "tick " << t;
      ASSERT_TRUE(view.blue_point.valid()) << "tick " << t;
      if (t == 1) {  // the head was still for this frame: check the stereo measurement too
        const double e = relative_error(view.blue_point, truth);
        worst_triangulation = std::max(worst_triangulation, e);
        EXPECT_LT(e, 0.02) << "depth " << truth.z();
      }
      if (view.fixation.error_px <= 2.0) {
        if (in_row++ == 0) converged_at = t;
      } else {
        in_row = 0;
      }
    }
    ASSERT_EQ(in_row, 3) << "not fixated within 28 ticks";
    EXPECT_LE(converged_at, 25);
    worst_ticks = std::max(worst_ticks, converged_at);
  }
  std::printf("static targets: 20 of %d drawn in view; slowest convergence %d ticks; worst first-frame "
              "triangulation error %.2f %% of depth\n",
              drawn, worst_ticks, 100 * worst_triangulation);
}

TEST_P(VisionInLoopOnRigs, HeadKeepsTheHandFixatedAlongTheStage1Motion) {
  TrackingConfig config;
  config.ticks = 500;
  config.start = kMiddle;
  long blue_seen = 0;
  const TrackingRun run = run_tracking(*loop_, config, [&](const TrackingSample&, const TickView& view, const rig::Observation&) {
    blue_seen += view.blue.left.seen + view.blue.right.seen;
  });
  EXPECT_EQ(blue_seen, 0) << "the blue target is hidden: no blue LED may be reported";
  const TrackingSummary& s = run.summary;
  ASSERT_TRUE(s.warmup_fixated) << "after " << s.warmup_ticks << " warm-up ticks";
  EXPECT_EQ(s.lost_ticks, 0);
  for (const TrackingSample& sample : run.samples) ASSERT_TRUE(sample.status_ok) << "tick " << sample.tick;
  EXPECT_LT(s.rms_error_px, 5.0);
  // The motion must actually have covered ground: both joints moved over a good part of their range.
  double lo0 = 1e9, hi0 = -1e9, lo1 = 1e9, hi1 = -1e9;
  for (const TrackingSample& sample : run.samples) {
    lo0 = std::min(lo0, sample.arm[0]), hi0 = std::max(hi0, sample.arm[0]);
    lo1 = std::min(lo1, sample.arm[1]), hi1 = std::max(hi1, sample.arm[1]);
  }
  EXPECT_GT(hi0 - lo0, 20 * kRadPerDeg);
  EXPECT_GT(hi1 - lo1, 20 * kRadPerDeg);
  std::printf("stage-1 tracking: %ld ticks, RMS %.2f px, max %.2f px, lost %ld; joints swept %.1f and %.1f deg\n",
              s.ticks, s.rms_error_px, s.max_error_px, s.lost_ticks, (hi0 - lo0) / kRadPerDeg, (hi1 - lo1) / kRadPerDeg);
}

TEST_P(VisionInLoopOnRigs, TriangulationMatchesGroundTruthOverTheWorkingRange) {
  loop_->follow(vision::Led::kRed);
  loop_->command_head({0.0, -20 * kRadPerDeg});
  double worst = 0.0, nearest = 1e9, farthest = 0.0;
  for (double j0 : {-40.0, -5.0, 30.0}) {
    for (double j1 : {45.0, 70.0, 95.0}) {
      SCOPED_TRACE("joints " + std::to_string(j0) + ", " + std::to_string(j1) + " deg");
      const Eigen::Vector2d q{j0 * kRadPerDeg, j1 * kRadPerDeg};
      TickView view = settle(q, std::nullopt, 120);
      ASSERT_TRUE(view.fixation.fixated) << "error " << view.fixation.error_px << " px";
      // One more tick with the head held, so that the frame and the truth agree in time.
      loop_->follow(std::nullopt);
      loop_->command_head(view.head);
      view = loop_->tick();
      loop_->follow(vision::Led::kRed);
      ASSERT_TRUE(view.red_point.valid());
      const Eigen::Vector3d truth = in_cyclopean(hand_led_world());
      const double e = relative_error(view.red_point, truth);
      EXPECT_LT(e, 0.02) << "truth " << truth.transpose() << ", measured " << view.red_point.position_m.transpose();
      worst = std::max(worst, e);
      nearest = std::min(nearest, truth.z());
      farthest = std::max(farthest, truth.z());
    }
  }
  EXPECT_LT(nearest, rig_case().nearest_below);
  EXPECT_GT(farthest, rig_case().farthest_above);
  std::printf("triangulation: depth %.3f to %.3f m, worst error %.2f %% of depth\n", nearest, farthest, 100 * worst);
}

TEST_P(VisionInLoopOnRigs, LedOutsideTheViewIsNotSeenUntilTheHeadTurnsBack) {
  loop_->follow(std::nullopt);
  TickView view = settle(kMiddle, Eigen::Vector2d(100 * kRadPerDeg, 0.0), 80);
  ASSERT_NEAR(view.head[0], 100 * kRadPerDeg, 0.01);
  ASSERT_FALSE(in_both_images(hand_led_world(), 0.0));
  ASSERT_FALSE(in_image(project(truth_->left_camera_frame(), hand_led_world()), -15.0));
  ASSERT_FALSE(in_image(project(truth_->right_camera_frame(), hand_led_world()), -15.0));
  expect_not_seen(view.red.left, "red, left");
  expect_not_seen(view.red.right, "red, right");
  EXPECT_FALSE(view.red_point.valid());

  // Following an LED that is not seen: an explicit invalid command, the head holds.
  loop_->follow(vision::Led::kRed);
  view = loop_->tick();
  EXPECT_FALSE(view.fixation.valid);
  EXPECT_EQ(view.fixation.d_pan_rad, 0.0);
  EXPECT_NEAR(loop_->head_command()[0], 100 * kRadPerDeg, 0.01);

  // Turning back: the first frame that sees the LED gives where it is, not where it was.
  loop_->command_head({0.0, -20 * kRadPerDeg});
  int first_seen = -1, fixated_at = -1;
  for (int t = 1; t <= 100 && fixated_at < 0; ++t) {
    view = loop_->tick();
    for (const auto& [obs, frame] : {std::pair{view.red.left, truth_->left_camera_frame()},
                                     std::pair{view.red.right, truth_->right_camera_frame()}}) {
      if (!obs.seen) continue;
      const auto expected = project(frame, hand_led_world());
      ASSERT_TRUE(expected);
      // Fully inside the image: the centroid of the whole disc is the centre's projection.
      if (in_image(expected, 15.0)) {
        EXPECT_LT((obs.pixel - *expected).norm(), 1.5) << frame << " tick " << t;
      }
    }
    if (first_seen < 0 && view.red.seen_by_both()) first_seen = t;
    if (view.fixation.fixated) fixated_at = t;
  }
  EXPECT_GT(first_seen, 0) << "never seen after turning back";
  EXPECT_GT(fixated_at, 0) << "never fixated after turning back";
  // The blue target was never placed: not seen throughout, also against the blue arm.
  expect_not_seen(view.blue.left, "blue, left");
  expect_not_seen(view.blue.right, "blue, right");
  std::printf("out of view: seen %d ticks after turning back, fixated after %d\n", first_seen, fixated_at);
}



TEST_P(VisionInLoopOnRigs, BothLedsInViewAreEachIdentified) {
  loop_->follow(vision::Led::kRed);
  TickView view = settle(kMiddle, std::nullopt, 120);
  ASSERT_TRUE(view.fixation.fixated);
  loop_->follow(std::nullopt);
  loop_->command_head(view.head);
  const Eigen::Isometry3d camera = pose("camera_optical_frame");
  // Offsets of the target from the hand LED in the cyclopean frame (x right, y down,
  // z away), m: far apart, close together (~2 LED diameters centre to centre), nearer.
  // (A target deeper than the hand to its right goes partly behind a finger: that is
  // the partial-occlusion case below, not this one.)
  const Eigen::Vector3d offsets[] = {{0.10, 0.0, 0.0}, {0.0, -0.06, 0.0}, {-0.03, -0.03, 0.0}, {0.0, -0.035, 0.0},
                                     {-0.06, 0.04, -0.1}};
  double worst_red = 0.0, worst_blue = 0.0;
  for (const Eigen::Vector3d& offset : offsets) {
    SCOPED_TRACE("offset " + std::to_string(offset.x()) + " " + std::to_string(offset.y()) + " " +
                 std::to_string(offset.z()));
    const Eigen::Vector3d hand = hand_led_world();
    const Eigen::Vector3d target = hand + camera.linear() * offset;
    ASSERT_TRUE(target_->place(target));
    view = loop_->tick();
    ASSERT_TRUE(view.red_point.valid());
    ASSERT_TRUE(view.blue_point.valid());
    const Eigen::Vector3d hand_c = in_cyclopean(hand_led_world()), target_c = in_cyclopean(target);
    const double red_error = relative_error(view.red_point, hand_c);
    const double blue_error = relative_error(view.blue_point, target_c);
    EXPECT_LT(red_error, 0.02);
    EXPECT_LT(blue_error, 0.02);
    // Identified, not merely near: each is closer to its own truth than to the other LED.
    EXPECT_LT((view.red_point.position_m - hand_c).norm(), (view.red_point.position_m - target_c).norm());
    EXPECT_LT((view.blue_point.position_m - target_c).norm(), (view.blue_point.position_m - hand_c).norm());
    worst_red = std::max(worst_red, red_error);
    worst_blue = std::max(worst_blue, blue_error);
  }
  std::printf("both LEDs in view: worst error red %.2f %%, blue %.2f %% of depth\n", 100 * worst_red,
              100 * worst_blue);
}

TEST_P(VisionInLoopOnRigs, TargetHiddenBehindThePalmIsNotSeenAndLeavesNoStalePosition) {
  loop_->follow(vision::Led::kRed);
  TickView view = settle(kMiddle, std::nullopt, 120);
  ASSERT_TRUE(view.fixation.fixated);
  loop_->follow(std::nullopt);
  loop_->command_head(view.head);
  const Eigen::Isometry3d camera = pose("camera_optical_frame");

  // First in view beside the hand, so that the tracker has a last position to forget.
  ASSERT_TRUE(target_->place(hand_led_world() + camera.linear() * Eigen::Vector3d(0.10, 0.0, 0.0)));
  view = loop_->tick();
  ASSERT_TRUE(view.blue.seen_by_both());

  // Then behind the palm, on the cyclopean line of sight through the palm's centre.
  const Eigen::Isometry3d palm = pose("gripper_palm");
  const Eigen::Vector3d palm_box_centre{0.0, 0.0, 0.03}, palm_half_size{0.04, 0.07, 0.03};  // URDF collision box
  const Eigen::Vector3d centre = palm * palm_box_centre;
  const Eigen::Vector3d behind = centre + 0.06 * (centre - camera.translation()).normalized();
  const double radius = 0.012;  // twice the rigs' target radius (0.006 m): hidden with a margin
  for (const std::string& eye : {truth_->left_camera_frame(), truth_->right_camera_frame()})
    ASSERT_TRUE(hidden_by_box(pose(eye).translation(), behind, radius, palm, palm_box_centre, palm_half_size))
        << "the construction does not hide the target from " << eye;
  ASSERT_TRUE(target_->place(behind));
  view = loop_->tick();
  expect_not_seen(view.blue.left, "blue, left");
  expect_not_seen(view.blue.right, "blue, right");
  EXPECT_FALSE(view.blue_point.valid());
  // The hand LED in front is unaffected.
  ASSERT_TRUE(view.red_point.valid());
  EXPECT_LT(relative_error(view.red_point, in_cyclopean(hand_led_world())), 0.02);
}

TEST_P(VisionInLoopOnRigs, TargetPartlyHiddenBehindTheHandLedLeavesTheHandRightAndIsExplicit) {
  partial_occlusions(false);
}

// A partly hidden LED's centroid is the visible crescent's, biased outward in both eyes
// (depth off by up to ~20 %): vision flags it partly hidden (blob smaller than a whole
// LED at its depth), so every position it gives is within 2 % of depth.
TEST_F(VisionInLoop, TargetPartlyHiddenBehindTheHandLedIsRightOrNotSeen) { partial_occlusions(true); }

INSTANTIATE_TEST_SUITE_P(Rigs, VisionInLoopOnRigs, ::testing::Values(kHeadInFront, kDefaultRig),
                         [](const ::testing::TestParamInfo<RigCase>& info) { return info.param.name; });

// The fixture's rig with a camera whose pixels are not square (fy = 600 px against fx =
// 686.2 px, rendered so): the loop must triangulate with both.
class VisionInLoopNonSquarePixels : public VisionInLoop {
 protected:
  std::string rig_file() override {
    std::ifstream in(kHeadInFrontRig);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    auto replace = [&text](const std::string& from, const std::string& to) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    };
    replace("fy: 686.2", "fy: 600.0");
    replace("model: ../urdf/eyehand_rig.urdf", "model: " + test::kRigUrdf);
    const std::string file = (dir_.path() / "non_square.yaml").string();
    std::ofstream(file) << text;
    return file;
  }
  eyehand::testing::TempDir dir_{"non_square_pixels"};
};

TEST_F(VisionInLoopNonSquarePixels, TriangulationTakesTheVerticalFocalLength) {
  ASSERT_DOUBLE_EQ(spec_.fy, 600.0);
  ASSERT_DOUBLE_EQ(loop_->stereo_geometry().fy, 600.0);
  // The head held still, tilted above the hand: the LED sits about 130 px below the
  // image centre, where Y depends on fy.
  loop_->follow(std::nullopt);
  const TickView view = settle({-5 * kRadPerDeg, 70 * kRadPerDeg}, Eigen::Vector2d(0.0, -15 * kRadPerDeg), 120);
  ASSERT_TRUE(view.red_point.valid());
  const Eigen::Vector3d truth = in_cyclopean(hand_led_world());
  ASSERT_GT(std::abs(truth.y()), 0.05) << "the LED is too near the image centre to tell fy from fx";
  EXPECT_LT(relative_error(view.red_point, truth), 0.02)
      << "truth " << truth.transpose() << ", measured " << view.red_point.position_m.transpose();
  vision::StereoGeometry one_focal_length = loop_->stereo_geometry();
  one_focal_length.fy = one_focal_length.fx;
  const vision::StereoPoint wrong = vision::triangulate(one_focal_length, view.red.left.pixel, view.red.right.pixel);
  EXPECT_GT(std::abs(wrong.position_m.y() - truth.y()), 0.1 * std::abs(truth.y()));
}

}  // namespace
}  // namespace eyehand::protocols
