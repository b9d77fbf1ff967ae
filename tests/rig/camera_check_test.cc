// StereoCamera::read checks every frame against the camera's spec, on a backend
// linked into this test whose camera delivers images of a size the rig file sets.
#include "tests/rig/rig_test_support.h"

#include "rig/backend_registry.h"

#include <gtest/gtest.h>

namespace eyehand::rig {
namespace {

using testing::config_from_text;

// Declares 64 x 48 and delivers `deliver: [width, height, channels]`.
class SizedCamera final : public StereoCamera {
 public:
  explicit SizedCamera(const ComponentContext& ctx) : StereoCamera(ctx.name) {
    const auto d = ctx.params.require<std::vector<int>>("deliver");
    if (d.size() != 3) ctx.params.fail("deliver", "expected [width, height, channels]");
    width_ = d[0], height_ = d[1], channels_ = d[2];
    ctx.params.finish();
  }

 protected:
  void do_configure() override {
    StereoSpec s;
    s.width = 64, s.height = 48, s.cx = 31.5, s.cy = 23.5, s.fx = s.fy = 70;
    set_spec(s);
  }
  Status do_read(StereoFrame& f) override {
    f.left = cv::Mat(height_, width_, CV_8UC(channels_), cv::Scalar::all(0));
    f.right = cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(0));  // the right eye is always right
    f.stamp = {0, ClockDomain::kHostSteady, ++sequence_, ""};
    return Status::ok();
  }

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  std::uint64_t sequence_ = 0;
};

class SizedCameraBackend final : public Backend {
 public:
  std::unique_ptr<StereoCamera> make_stereo_camera(const ComponentContext& ctx) override {
    return std::make_unique<SizedCamera>(ctx);
  }
};

const LinkedBackend kSized{"sized_camera_test", "a camera that delivers the size it is told (camera_check_test)",
                           [](const BackendContext&) { return std::make_unique<SizedCameraBackend>(); }};

Status observe_once(const std::string& deliver) {
  Rig rig(config_from_text("components:\n  stereo: {backend: sized_camera_test, deliver: " + deliver + "}\n"));
  rig.activate();
  Observation obs;
  return rig.observe(obs);
}

TEST(CameraCheck, AFrameOfTheSpecsSizeIsAccepted) { EXPECT_TRUE(observe_once("[64, 48, 3]")); }

TEST(CameraCheck, AFrameOfAnotherSizeIsADeviceErrorNamingTheBackendAndBothSizes) {
  for (const std::string& bad : {std::string("[640, 480, 3]"), std::string("[64, 47, 3]"), std::string("[0, 0, 3]")}) {
    const Status s = observe_once(bad);
    EXPECT_EQ(s.code(), StatusCode::kDeviceError) << bad;
    EXPECT_NE(s.message().find("backend 'sized_camera_test'"), std::string::npos) << s;
    EXPECT_NE(s.message().find("left image"), std::string::npos) << s;
    EXPECT_NE(s.message().find("64 x 48"), std::string::npos) << s;
  }
}

TEST(CameraCheck, AGreyFrameIsADeviceError) {
  const Status s = observe_once("[64, 48, 1]");
  EXPECT_EQ(s.code(), StatusCode::kDeviceError);
  EXPECT_NE(s.message().find("1 channel"), std::string::npos) << s;
}

}  // namespace
}  // namespace eyehand::rig
