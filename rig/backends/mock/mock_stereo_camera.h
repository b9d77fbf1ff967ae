// A synthetic stereo camera: a shaded background with the hand LED (red disc) and
// the target (blue disc) drawn where a pinhole projection of the mock world puts
// them, so vision-in-the-loop code runs against it. Frames are drawn on demand,
// once per tick, from a generator seeded by (seed, tick): the same run gives the
// same pixels however often it is read.
#pragma once

#include "rig/backend.h"
#include "rig/backends/mock/mock_faults.h"
#include "rig/backends/mock/mock_world.h"

namespace eyehand::rig::mock {

class MockStereoCamera : public StereoCamera {
 public:
  // Reads width, height, fx, fy, cx, cy, led_radius, faults. Throws ConfigError.
  MockStereoCamera(const ComponentContext& ctx, const MockWorld& world);

 protected:
  void do_configure() override;
  void do_cleanup() override;
  Status do_read(StereoFrame& frame) override;

 private:
  void draw(std::uint64_t tick, StereoFrame& out) const;
  bool decide(int every, double probability, std::uint64_t tick, std::uint64_t salt) const;

  const MockWorld& world_;
  std::uint64_t seed_;
  StereoSpec spec_;
  // "clock: host_steady" stamps frames on the host's clock, `latency` s before the
  // tick ends, as a real camera delivers a frame after its exposure (beside device
  // joint groups, which stamp on that clock).
  bool host_clock_ = false;
  double latency_ = 0.0;
  double led_radius_ = 0.01;  // m
  FaultOptions faults_;

  cv::Mat background_;                // drawn once at configure
  StereoFrame last_;                  // the frame last delivered
  std::uint64_t last_tick_ = ~0ull;   // tick of last_
  std::uint64_t last_scene_ = 0;      // scene version of last_
  bool have_last_ = false;
};

}  // namespace eyehand::rig::mock
