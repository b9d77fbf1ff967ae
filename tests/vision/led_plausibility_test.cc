// A detection that is no LED at all is refused: far larger than the LED's sphere at its
// triangulated depth (a lit red cover of the robot), or not round. Checked against
// synthetic frames whose LED disks have their exact area coverage, at the depth a
// sphere of the configured radius would have to be at for the measured disparity.
#include "vision/led_size.h"

#include "tests/vision/synthetic_scene.h"
#include "vision/led_detector.h"
#include "vision/stereo_geometry.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace eyehand::vision {
namespace {

using testing::Disk;
using testing::frame_with;

constexpr double kRadius = 0.012;  // m, the LED sphere

// Both eyes' frames for something at depth z straight ahead: the left image has it at
// u = cx + d/2, the right at cx - d/2, disparity d = fx B / z.
struct Pair {
  cv::Mat left, right;
};

// The detections and the triangulated point of `draw`n things in both eyes.
StereoPoint judged(const StereoGeometry& g, const Pair& pair, const LedSizeCheck& check, bool* flagged) {
  const LedDetector detector;
  StereoLedObservation seen{detector.detect_full(pair.left, Led::kRed), detector.detect_full(pair.right, Led::kRed)};
  EXPECT_TRUE(seen.seen_by_both());
  StereoPoint p = triangulate(g, seen.left.pixel, seen.right.pixel);
  EXPECT_TRUE(p.valid());
  *flagged = flag_not_a_marker(g, check, seen, p);
  return p;
}

Pair disks_at(const StereoGeometry& g, double depth, double radius_px) {
  const double d = g.fx * g.baseline_m / depth;
  return {frame_with({Disk{{g.cx + d / 2, 300.0}, radius_px}}, 1), frame_with({Disk{{g.cx - d / 2, 300.0}, radius_px}}, 2)};
}

TEST(NotAMarker, AWholeLedAtItsDepthPassesAtEverySize) {
  const StereoGeometry g;
  LedSizeCheck check{.radius_m = kRadius};
  for (double depth : {0.5, 3.0}) {  // 16 px and 2.7 px in radius
    bool flagged = true;
    const StereoPoint p = judged(g, disks_at(g, depth, g.fx * kRadius / depth), check, &flagged);
    EXPECT_FALSE(flagged) << depth << " m";
    EXPECT_EQ(p.status, TriangulationStatus::kOk);
  }
  // A small camera (the 320 x 240 rig): the LED is 1.4 px in radius, its blurred blob many
  // times the disc's area.
  StereoGeometry small;  // a 320 x 240 image of the same field
  small.width = 320, small.height = 240, small.fx = small.fy = 343.1, small.cx = 159.5, small.cy = 119.5;
  bool flagged = true;
  const double d = small.fx * small.baseline_m / 1.5;
  const Pair pair{frame_with({Disk{{small.cx + d / 2, 200.0}, small.fx * 0.006 / 1.5}}, 3, 320, 240),
                  frame_with({Disk{{small.cx - d / 2, 200.0}, small.fx * 0.006 / 1.5}}, 4, 320, 240)};
  judged(small, pair, LedSizeCheck{.radius_m = 0.006}, &flagged);
  EXPECT_FALSE(flagged);
}

TEST(NotAMarker, FarTooLargeAtItsDepthIsRefused) {
  const StereoGeometry g;
  const double depth = 1.5;  // the LED would be 5.5 px in radius there
  bool flagged = false;
  const Pair big = disks_at(g, depth, 4 * g.fx * kRadius / depth);
  const StereoPoint p = judged(g, big, LedSizeCheck{.radius_m = kRadius}, &flagged);
  EXPECT_TRUE(flagged);
  EXPECT_EQ(p.status, TriangulationStatus::kNotAMarker);
  EXPECT_FALSE(p.position_m.allFinite());
  // Without a radius nothing is judged.
  judged(g, big, LedSizeCheck{}, &flagged);
  EXPECT_FALSE(flagged);
}

TEST(NotAMarker, AnElongatedRedPartIsRefused) {
  const StereoGeometry g;
  const double depth = 1.5, d = g.fx * g.baseline_m / depth;
  // A red bar 40 x 6 px (a lit cover's edge) in both eyes, at the LED's disparity.
  Pair pair;
  for (int eye = 0; eye < 2; ++eye) {
    cv::Mat image = testing::make_background();
    const double u = g.cx + (eye == 0 ? d / 2 : -d / 2);
    cv::rectangle(image, cv::Rect(static_cast<int>(u) - 20, 297, 40, 6), cv::Scalar(20, 30, 250), cv::FILLED);
    (eye == 0 ? pair.left : pair.right) = image;
  }
  bool flagged = false;
  judged(g, pair, LedSizeCheck{.radius_m = kRadius}, &flagged);
  EXPECT_TRUE(flagged);
}

}  // namespace
}  // namespace eyehand::vision
