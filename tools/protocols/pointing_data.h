// The pointing experiment's data (SPEC 5): a ball (the rig's blue target LED sphere) shown
// at random in a cube out of the arm's reach; the head fixates the cube's centre once and
// holds that posture, so the whole cube stays in view of both cameras; for each ball, the
// LED detector finds it in both images, the teacher triangulates it, solves the IK towards
// it and the arm is driven there. Collected through the rig interface (a simulated rig:
// the simulator places the ball; on a rig without a target placer, ground truth or both, as
// hardware is, someone presents it and the collection waits until it is seen still at a new
// place, with the camera pose and the hand taken from the forward kinematics of the
// measured joints).
#pragma once

#include "rig/rig.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/pointing_geometry.h"
#include "tools/protocols/pointing_table.h"
#include "tools/protocols/pointing_teacher.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace eyehand::protocols {

// Where each sample's ball comes from.
enum class BallSource {
  kAuto,       // placed when the rig has a target placer and ground truth, else presented
  kPlaced,     // the rig's target placer puts it at a seeded random point of the cube; the
               // rig's ground truth gives the camera pose and the hand (a simulated rig)
  kPresented,  // someone shows it; nothing but the rig's cameras and joint states is used
};

// The box a rig file's pointing_cube: places (RigConfig::pointing_cube), else BallCube's
// default, which was placed for the URDF's own head.
BallCube rig_ball_cube(const rig::RigConfig& rig);

struct PointingCollectionConfig {
  int samples = 491;       // the paper's data set size
  int test_samples = 100;  // drawn at random from the samples; the rest (391) train
  std::uint64_t seed = 1;  // ball positions and the split
  BallCube cube;           // a rig's own: rig_ball_cube(rig.config())
  HandEyeConfig hand_eye;  // detector and fixation for the initial fixation of the cube centre
  int fixation_max_ticks = 200;   // ticks allowed to fixate the cube centre
  double image_margin_px = 8.0;   // every cube corner this far inside both images, or the collection stops
  int drive_max_ticks = 150;      // ticks allowed for the arm to reach an IK posture
  double drive_tolerance_rad = 2e-3;  // arm settled: every joint within this of its target
  int max_redraws = 20;           // consecutive balls not seen by both cameras before giving up
  // Off (the default): the head holds the cube-centre posture for every ball. On: the head
  // fixates each ball before its pixels are read, so the pixels sit at the image centres
  // and carry little more than the disparity (a demonstration of why the default is off).
  bool fixate_each_ball = false;
  // Detection noise (px, standard deviation): each sample's four pixel coordinates get a
  // seeded Gaussian error before the teacher triangulates them, as from a detector less
  // precise than the sub-pixel centroid on a noise-free image. 0: the detections as found.
  double detection_noise_px = 0.0;
  // Off: the learners' pixels and the teacher's ball are the same noisy measurement, as on a
  // rig that triangulates what it detects. On: the teacher triangulates a detection of its
  // own with an independent error of the same size, as on the iCub, whose stereo module
  // measured the ball apart from the tracker that gave the recorded pixels.
  bool teacher_own_detection = false;

  BallSource ball_source = BallSource::kAuto;
  // kPresented: the ball of a sample is taken once both cameras have seen it within
  // presentation_still_m of the previous tick for presentation_still_ticks ticks in a row, at
  // least presentation_min_move_m from the previous sample's ball (so the same presentation
  // is never taken twice); presentation_max_ticks without that ends the collection.
  int presentation_max_ticks = 750;  // 30 s at the 40 ms tick
  int presentation_still_ticks = 3;
  double presentation_still_m = 0.003;
  double presentation_min_move_m = 0.02;
  // kPresented: called when the ball is wanted: sample -1 is the cube centre (shown once,
  // for the head to fixate), then 0..samples-1 anywhere in the cube. The command line
  // prompts the operator here; empty: nobody is told (a recording, or a presenter that
  // moves by itself).
  std::function<void(int sample)> ask_for_ball;
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

// Rows are samples. Pixels (u, v) with (0, 0) the centre of the top-left pixel.
struct PointingDataset {
  Eigen::MatrixXd pixels;             // N x 4: i_L, j_L, i_R, j_R (px) of the ball
  Eigen::MatrixXd ball_true;          // N x 3: where the ball was placed (world, m); NaN when presented
  Eigen::MatrixXd ball_triangulated;  // N x 3: the teacher's stereo estimate (world, m)
  Eigen::MatrixXd head_joints;        // N x 2: measured pan, tilt held during the sample (rad)
  Eigen::MatrixXd fixation;           // N x 3: pan, tilt, vergence that would fixate the triangulated ball (rad)
  Eigen::MatrixXd joints;             // N x 7: the teacher's IK posture (rad)
  Eigen::MatrixXd joints_measured;    // N x 7: the arm's measured posture after driving (rad)
  Eigen::MatrixXd hand;               // N x 3: hand LED after driving (world, m): the rig's ground truth when
                                      //   placed, the forward kinematics of joints_measured when presented
  Eigen::MatrixXd hand_fk;            // N x 3: forward kinematics of `joints` (world, m)
  Eigen::VectorXd ik_error;           // N: |triangulated ball - IK hand| (m)
  Eigen::VectorXd stamp_s;            // N: frame time of the stereo pair (s)
  Eigen::VectorXd drive_ticks;        // N: ticks the arm took to settle
  std::vector<char> test;             // N: 1 for a test sample
  nlohmann::ordered_json info;        // how the data were collected (for the manifest)

  int size() const { return static_cast<int>(pixels.rows()); }
  // Whether ball_true is known (placed balls), and the balls evaluation measures against:
  // ball_true when known, else the teacher's triangulation (all a real rig knows).
  bool has_ball_truth() const { return ball_true.allFinite(); }
  const Eigen::MatrixXd& reference_balls() const { return has_ball_truth() ? ball_true : ball_triangulated; }
  std::vector<int> train_rows() const;
  std::vector<int> test_rows() const;
  void resize(int n);
};

// Rows `rows` of `m`, in that order.
Eigen::MatrixXd select_rows(const Eigen::MatrixXd& m, const std::vector<int>& rows);


// Collects config.samples samples on an active rig with a stereo camera and "arm"/"head"
// groups holding the teacher's joints (and, for placed balls, a target placer and ground
// truth). Shows a progress bar when `progress` (on a terminal only). Throws
// std::invalid_argument for a bad config or a rig without those capabilities,
// std::runtime_error when the head cannot fixate the cube centre, a cube corner is outside
// an image, a placed ball is not seen max_redraws times in a row, a presented one is not
// taken within presentation_max_ticks, or the rig reports a device error.
PointingDataset collect_pointing_data(rig::Rig& rig, const PointingTeacher& teacher,
                                      const PointingCollectionConfig& config, bool progress = true);

// Writes dir/samples.csv and then dir/manifest.json (`manifest` plus counts, columns and
// the dataset's info, "complete": true last), each through a temporary file and a rename.
// Throws std::runtime_error naming the file on an I/O error.
void write_pointing_data(const std::filesystem::path& dir, const PointingDataset& data,
                         nlohmann::ordered_json manifest);

// Reads what write_pointing_data wrote. Throws std::runtime_error naming the file (and the
// line and column for a bad value; NaN is allowed only in ball_x..ball_z) when the manifest is missing or not complete, the
// CSV's header or a row is malformed, its rows are not the manifest's samples (train and
// test counted apart: a file cut at a row boundary), or a file is not a regular file or
// above its size limit (model/input_file.h).
PointingDataset read_pointing_data(const std::filesystem::path& dir);
// The same on the files' text (what the fuzz target drives); labels start the messages.
PointingDataset parse_pointing_data(const std::string& manifest_text, const std::string& csv_text,
                                    const std::string& manifest_label, const std::string& csv_label);

}  // namespace eyehand::protocols
