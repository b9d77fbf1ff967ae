// One control tick of the hand-eye experiments, against the rig interface only: write the
// arm and head commands, step, observe, find both LEDs in both eyes, triangulate them, and
// compute the fixation correction for the LED the head follows. Every protocol (stage 1,
// stage 2, reaching) is a sequence of these ticks, so they run unchanged on the simulator,
// a recording or hardware.
#pragma once

#include "rig/rig.h"
#include "tools/protocols/experiment_roles.h"
#include "tools/protocols/tick_observer.h"
#include "vision/fixation.h"
#include "vision/led_detector.h"
#include "vision/led_size.h"
#include "vision/stereo_geometry.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace eyehand::protocols {

struct HandEyeConfig {
  ExperimentJoints joints;
  // Blue needs a wider margin than the library default: the rig's blue arm links reach
  // a blue excess of ~81 under the light, the target LED ~200.
  vision::LedDetectorConfig detector{.blue = {0, 150.0, 110.0}};
  // The markers' radii (m), from the rig's roles (the hand marker's sphere, the target's
  // radius). A detection much smaller than a whole LED at its triangulated depth is
  // flagged partly hidden rather than given a biased position. 0: no check.
  vision::LedSizeCheck red_size;
  vision::LedSizeCheck blue_size;
  // Gain 1.2: the head's position servo carries out ~70 % of a step within one tick, so
  // 0.8 let a moving hand lag ~4 px RMS; 1.2 halves that with no overshoot on steps. The
  // signs come from the rig's gaze axes (resolve_roles).
  vision::FixationConfig fixation{.gain = 1.2, .max_step_rad = 0.15, .tolerance_px = 2.0,
                                  .tick_s = 0.040, .pan_sign = +1.0, .tilt_sign = +1.0};
  // A rig whose step or observation fails this many ticks in a row (a device that stopped
  // answering, a servo in overload, a camera that stopped) ends the run: tick() throws
  // std::runtime_error with the last status, instead of a protocol skipping ticks until
  // its budget runs out. 50 ticks: 2 s at the papers' 25 Hz.
  int max_failed_ticks = 50;
  // Ask a camera that offers them (StereoCamera::supports_regions) for the local search
  // windows only, as an industrial camera reads out an area of interest: the simulator
  // then renders only those. A tick whose search needs more (an LED lost, a region cut by
  // its window) reads the whole frame of the same instant and searches again, so every
  // detection is the one of whole frames, to the bit. Off while the rig records (a
  // recording keeps whole frames).
  bool regions_of_interest = true;
  void validate() const;
};

// What one tick measured. Angles in rad, pixels as (u, v) with (0,0) the centre of the
// top-left pixel.
struct TickView {
  rig::Status status;           // the rig's step/observe status (a dropped frame, a fault)
  double stamp_s = 0.0;         // frame time (s)
  Eigen::Vector2d arm{0, 0};    // measured experiment joints (joint0, joint1)
  Eigen::Vector2d head{0, 0};   // measured pan, tilt
  vision::StereoLedObservation red, blue;  // detections (not seen is explicit)
  // Triangulated; invalid when not seen by both, and kPartlyHidden (no position) when
  // a blob is too small for a whole LED at its depth.
  vision::StereoPoint red_point, blue_point;
  vision::FixationCommand fixation;  // correction for the followed LED (invalid when none)
  // The head posture that fixates the followed LED now: measured pan/tilt plus the full
  // (gain 1, unsaturated) correction, and the vergence at the LED's range. Removes the
  // one-tick lag of following a moving LED. Valid when `fixation.valid`.
  Eigen::Vector3d fixating_posture{0, 0, 0};  // (pan, tilt, vergence) rad
};

// `base` with the roles' joints, home (unless `base` has one), marker colours and radii
// and fixation signs.
HandEyeConfig with_roles(HandEyeConfig base, const RigRoles& roles);

class HandEyeLoop {
 public:
  // The rig must be active and have the arm and gaze joint groups and a stereo camera.
  // A config whose joints are not named takes the rig's roles (resolve_roles, which
  // throws naming the experiments: key at fault). Throws std::invalid_argument when a
  // configured joint is not in its group.
  HandEyeLoop(rig::Rig& rig, const HandEyeConfig& config);

  // Arm targets for the two experiment joints (rad); the others hold `home`.
  void command_arm(const Eigen::Vector2d& q);
  // Head targets (pan, tilt), rad, used when no LED is followed.
  void command_head(const Eigen::Vector2d& pan_tilt);
  // Which LED the head keeps fixated; none holds the head still.
  void follow(std::optional<vision::Led> led) { follow_ = led; }
  // Whether tick() looks for the blue target LED (it does unless told): protocols that
  // never use it turn it off, for an absent LED costs a full-frame search every tick.
  // Off, TickView::blue stays unseen.
  void search_target(bool on);

  // One tick: write, step, observe, detect, triangulate, fixate. A device problem is the
  // returned view's status; the next tick carries on.
  TickView tick();
  // Watches every tick from now on (nullptr: none); not owned, it must outlive the loop
  // or be reset first.
  void set_observer(TickObserver* observer) { observer_ = observer; }
  // Ticks until the followed LED is fixated for `hold` consecutive ticks or `max_ticks`
  // pass; returns the last view (check view.fixation.fixated).
  TickView settle(int max_ticks, int hold = 3);

  const Eigen::Vector2d& arm_command() const { return arm_target_; }
  const Eigen::Vector2d& head_command() const { return head_target_; }
  rig::Rig& rig() { return rig_; }
  // What the last tick observed (frame and joint states); the images may share the
  // backend's buffers until the next tick: clone to keep them.
  const rig::Observation& observation() const { return observation_; }
  const vision::StereoGeometry& stereo_geometry() const { return geometry_; }
  // The rig's roles (ranges, starts, signs) and the settings this loop runs with.
  const RigRoles& roles() const { return roles_; }
  const HandEyeConfig& config() const { return config_; }
  long ticks() const { return ticks_; }
  // Ticks on which the followed marker was fixated, and on which the hand marker was seen
  // by both eyes: what a protocol that found too few samples reports.
  long fixated_ticks() const { return fixated_ticks_; }
  long hand_seen_ticks() const { return hand_seen_ticks_; }
  // Frames read as regions of interest that held everything the search needed, and
  // those read again whole because they did not.
  long region_frames() const { return region_frames_; }
  long whole_rereads() const { return whole_rereads_; }
  // Detections rejected as no marker (too large at their depth, or not round): a lit
  // coloured part of the robot, say.
  long implausible_detections() const { return implausible_; }
  // Arm joint limits of the experiment joints (rad).
  Eigen::Vector2d arm_lower() const { return arm_lower_; }
  Eigen::Vector2d arm_upper() const { return arm_upper_; }

 private:
  rig::JointGroup& arm_group() { return rig_.joint_group(config_.joints.arm_group); }
  rig::JointGroup& gaze_group() { return rig_.joint_group(config_.joints.gaze_group); }
  void count_failure(const rig::Status& s);  // throws after max_failed_ticks in a row
  // The LEDs of this tick's frame into `view`, reading the whole frame again when the
  // regions it had were not enough; then asks for the next tick's regions.
  void detect(TickView& view);
  bool use_regions() const;
  TickView measure_tick();  // tick() without the observer

  rig::Rig& rig_;
  RigRoles roles_;
  HandEyeConfig config_;
  vision::LedTracker tracker_;
  vision::FixationController fixation_;
  vision::StereoGeometry geometry_;
  std::size_t joint0_, joint1_, pan_, tilt_;
  std::optional<std::size_t> vergence_;
  std::vector<double> arm_command_;
  Eigen::Vector2d arm_target_{0, 0}, head_target_{0, 0};
  Eigen::Vector2d arm_lower_, arm_upper_;
  std::optional<vision::Led> follow_;
  bool search_target_ = true;
  cv::Rect next_left_, next_right_;  // regions of interest for the next tick's frame (empty: whole)
  rig::Observation observation_;
  long ticks_ = 0;
  long region_frames_ = 0, whole_rereads_ = 0, implausible_ = 0;
  long fixated_ticks_ = 0, hand_seen_ticks_ = 0;
  int failed_in_a_row_ = 0;
  TickObserver* observer_ = nullptr;
};

}  // namespace eyehand::protocols
