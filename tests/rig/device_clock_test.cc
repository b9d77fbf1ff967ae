// Device clocks: a kDevice stamp says whose clock it was read from, and two devices'
// clocks are kept apart as two domains are (history, read_at, observe), and recorded.
#include "tests/rig/rig_test_support.h"

#include "rig/backend_registry.h"
#include "rig/recording.h"

#include <gtest/gtest.h>

namespace eyehand::rig {
namespace {

using testing::config_from_text;
using testing::TempDir;

constexpr std::int64_t kTickNs = 40'000'000;

// Every sample is stamped on the clock of the device named by `device:` in the
// component's section, at ticks x 40 ms of that clock.
struct Ticks {
  std::int64_t count = 0;
};

class DeviceClockGroup final : public JointGroup {
 public:
  DeviceClockGroup(const ComponentContext& ctx, const Ticks& ticks)
      : JointGroup(ctx.name), device_(ctx.params.get<std::string>("device", "")), ticks_(ticks) {
    ctx.params.finish();
  }

 protected:
  void do_configure() override { set_spec({{{"j", JointKind::kRevolute, -1, 1, 1, 0}}}); }
  Status do_read(JointGroupState& s) override {
    s.position = {0.01 * static_cast<double>(ticks_.count)};
    s.velocity = {0.25};
    s.effort = {0};
    s.stamp = {ticks_.count * kTickNs, ClockDomain::kDevice, static_cast<std::uint64_t>(ticks_.count), device_};
    return Status::ok();
  }
  Status do_write(const std::vector<double>&) override { return Status::ok(); }

 private:
  std::string device_;
  const Ticks& ticks_;
};

class DeviceClockCamera final : public StereoCamera {
 public:
  DeviceClockCamera(const ComponentContext& ctx, const Ticks& ticks)
      : StereoCamera(ctx.name), device_(ctx.params.get<std::string>("device", "")), ticks_(ticks) {
    ctx.params.finish();
  }

 protected:
  void do_configure() override {
    StereoSpec s;
    s.width = 32, s.height = 24, s.cx = 15.5, s.cy = 11.5, s.fx = s.fy = 40;
    set_spec(s);
  }
  Status do_read(StereoFrame& f) override {
    f.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0));
    f.right = f.left.clone();
    f.stamp = {ticks_.count * kTickNs, ClockDomain::kDevice, static_cast<std::uint64_t>(ticks_.count), device_};
    return Status::ok();
  }

 private:
  std::string device_;
  const Ticks& ticks_;
};

class DeviceClockBackend final : public Backend {
 public:
  std::unique_ptr<JointGroup> make_joint_group(const ComponentContext& ctx) override {
    return std::make_unique<DeviceClockGroup>(ctx, ticks_);
  }
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    return std::make_unique<DeviceClockCamera>(ctx, ticks_);
  }
  Status step() override {
    ++ticks_.count;
    return Status::ok();
  }

 private:
  Ticks ticks_;
};

const LinkedBackend kDeviceClock{"device_clock_test", "samples stamped on named device clocks (device_clock_test)",
                                 [](const BackendContext&) { return std::make_unique<DeviceClockBackend>(); }};

std::string rig_yaml(const std::string& arm_device, const std::string& camera_device) {
  return "components:\n  arm: {backend: device_clock_test, device: \"" + arm_device +
         "\"}\n  stereo: {backend: device_clock_test, device: \"" + camera_device + "\"}\n";
}

TEST(DeviceClock, OneDevicesClockPairsFramesAndJoints) {
  Rig rig(config_from_text(rig_yaml("head unit", "head unit")));
  rig.activate();
  Observation obs;
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(rig.step());
    ASSERT_TRUE(rig.observe(obs)) << "tick " << t;
  }
  EXPECT_EQ(obs.joint_state("arm").stamp.device, "head unit");
  EXPECT_EQ(obs.frame.stamp.device, "head unit");
}

TEST(DeviceClock, TwoDevicesClocksAreNotComparedEvenAtTheSameCount) {
  Rig rig(config_from_text(rig_yaml("arm bus", "camera")));
  rig.activate();
  ASSERT_TRUE(rig.step());
  Observation obs;
  const Status s = rig.observe(obs);
  EXPECT_EQ(s.code(), StatusCode::kStale);
  EXPECT_NE(s.message().find("device 'arm bus'"), std::string::npos) << s;
  EXPECT_NE(s.message().find("device 'camera'"), std::string::npos) << s;
}

TEST(DeviceClock, ADeviceStampWithoutADeviceIsADeviceError) {
  Rig rig(config_from_text(rig_yaml("", "camera")));
  rig.configure();
  JointGroupState state;
  const Status s = rig.arm().read(state);
  EXPECT_EQ(s.code(), StatusCode::kDeviceError);
  EXPECT_NE(s.message().find("must name its device"), std::string::npos) << s;
  Rig comma(config_from_text(rig_yaml("arm", "cam,left")));
  comma.configure();
  StereoFrame frame;
  EXPECT_EQ(comma.stereo().read(frame).code(), StatusCode::kDeviceError);
}

TEST(DeviceClock, ARecordingKeepsWhoseClockEachStampIs) {
  TempDir tmp("device_clock");
  const auto dir = tmp.path() / "rec";
  Rig rig(config_from_text(rig_yaml("arm bus", "arm bus")));
  rig.record_to(dir);
  rig.activate();
  Observation obs;
  for (int t = 0; t < 2; ++t) {
    ASSERT_TRUE(rig.step());
    ASSERT_TRUE(rig.observe(obs));
  }
  rig.deactivate();
  const RecordingReader reader(dir);
  ASSERT_FALSE(reader.group("arm").empty());
  for (const auto& sample : reader.group("arm")) {
    EXPECT_EQ(sample.stamp.domain, ClockDomain::kDevice);
    EXPECT_EQ(sample.stamp.device, "arm bus");
  }
  EXPECT_EQ(reader.frames().back().stamp.device, "arm bus");
}

// A group whose device is switched between samples: read_at interpolates only
// between samples of the clock it is asked about.
class SwitchingGroup : public JointGroup {
 public:
  SwitchingGroup() : JointGroup("switching") {}
  std::int64_t t_ns = 0;
  std::uint64_t seq = 0;
  std::string device = "a";

 protected:
  void do_configure() override { set_spec({{{"j", JointKind::kRevolute, -10, 10, 1, 0}}}); }
  Status do_read(JointGroupState& s) override {
    s.position = {1e-9 * static_cast<double>(t_ns)};
    s.velocity = {1};
    s.effort = {0};
    s.stamp = {t_ns, ClockDomain::kDevice, seq, device};
    return Status::ok();
  }
  Status do_write(const std::vector<double>&) override { return Status::ok(); }
};

TEST(DeviceClock, HistoryStartsAgainWhenTheDeviceChanges) {
  SwitchingGroup g;
  g.configure();
  JointGroupState s;
  for (int k = 0; k < 2; ++k) {
    g.t_ns = k * kTickNs, g.seq = k + 1;
    ASSERT_TRUE(g.read(s));
  }
  ASSERT_TRUE(g.read_at({kTickNs / 2, ClockDomain::kDevice, 0, "a"}, s));
  EXPECT_EQ(s.stamp.time_ns, kTickNs / 2) << "interpolated on device a";
  g.device = "b";
  g.t_ns = 2 * kTickNs, g.seq = 3;
  ASSERT_TRUE(g.read_at({kTickNs + kTickNs / 2, ClockDomain::kDevice, 0, "b"}, s));
  EXPECT_EQ(s.stamp.time_ns, 2 * kTickNs) << "one sample of device b: nothing to interpolate";
  EXPECT_EQ(s.stamp.device, "b");
}

}  // namespace
}  // namespace eyehand::rig
