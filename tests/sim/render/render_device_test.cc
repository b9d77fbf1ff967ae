// The EGL device choice on this machine's Mesa: its software device is enumerated and
// selectable, `auto` (no hardware device here) renders with the same llvmpipe to the
// bit, a bad index or an unknown word is refused with the devices listed, and
// EYEHAND_RENDER_DEVICE overrides the configured device.
#include "sim/render/egl_context.h"
#include "sim/render/render_device.h"
#include "sim/render/renderer.h"
#include "tests/sim/render/test_scenes.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cstdlib>
#include <functional>
#include <optional>
#include <string>

namespace eyehand::render {
namespace {

// Sets an environment variable for the test's scope and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(RenderDevice, ParsesTheThreeFormsAndRefusesOthers) {
  EXPECT_EQ(RenderDevice::parse("auto").kind, RenderDevice::Kind::kAuto);
  EXPECT_EQ(RenderDevice::parse("software").kind, RenderDevice::Kind::kSoftware);
  const RenderDevice two = RenderDevice::parse("2");
  EXPECT_EQ(two.kind, RenderDevice::Kind::kIndex);
  EXPECT_EQ(two.index, 2);
  for (const char* text : {"auto", "software", "2"}) EXPECT_EQ(RenderDevice::parse(text).text(), text);
  for (const char* bad : {"", "gpu", "-1", "1.5", "0x1", "99999"}) {
    const std::string what = what_of([&] { RenderDevice::parse(bad); });
    EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("auto, software or a device index"), std::string::npos) << what;
  }
}

TEST(RenderDevice, TheEnvironmentOverridesTheConfiguredDevice) {
  {
    ScopedEnv env(kRenderDeviceVariable, "software");
    EXPECT_EQ(effective_render_device({}).kind, RenderDevice::Kind::kSoftware);
  }
  {
    ScopedEnv env(kRenderDeviceVariable, "");
    EXPECT_EQ(effective_render_device(RenderDevice::parse("3")).index, 3) << "an empty variable overrides nothing";
  }
  ScopedEnv env(kRenderDeviceVariable, "nvidia");
  const std::string what = what_of([] { effective_render_device({}); });
  EXPECT_NE(what.find("EYEHAND_RENDER_DEVICE"), std::string::npos) << what;
  EXPECT_NE(what.find("'nvidia'"), std::string::npos) << what;
}

TEST(EglDevices, MesasSoftwareDeviceIsEnumeratedAndSelectable) {
  const auto devices = egl_devices();
  ASSERT_FALSE(devices.empty()) << "EGL_EXT_device_enumeration lists no device";
  int software = -1;
  for (const auto& d : devices)
    if (d.software && software < 0) software = d.index;
  ASSERT_GE(software, 0) << egl_device_list(devices);
  EXPECT_NE(devices[static_cast<std::size_t>(software)].extensions.find("EGL_MESA_device_software"), std::string::npos);

  for (const RenderDevice& choice : {RenderDevice::parse("software"), RenderDevice::parse(std::to_string(software))}) {
    EglContext context(GlProfile::kCore33, choice);
    EXPECT_EQ(context.egl_platform(), "device (EGL_EXT_platform_device)") << choice.text();
    EXPECT_EQ(context.egl_device(), devices[static_cast<std::size_t>(software)].description());
    EXPECT_NE(context.gl_renderer().find("llvmpipe"), std::string::npos) << context.gl_renderer();
    EXPECT_FALSE(context.gl_vendor().empty());
  }
}

TEST(EglDevices, ABadIndexIsRefusedWithTheDevicesListed) {
  const auto devices = egl_devices();
  const RenderDevice beyond{RenderDevice::Kind::kIndex, static_cast<int>(devices.size())};
  const std::string what = what_of([&] { EglContext context(GlProfile::kCore33, beyond); });
  EXPECT_NE(what.find("render device " + beyond.text() + ": no such EGL device"), std::string::npos) << what;
  for (const auto& d : devices) EXPECT_NE(what.find(d.description()), std::string::npos) << what;
}

// No hardware device on this machine: auto falls back to Mesa's surfaceless platform,
// which renders with the same llvmpipe as the software device, image for image.
TEST(EglDevices, AutoPicksTheSoftwareRendererHere) {
  bool hardware = false;
  for (const auto& d : egl_devices()) hardware = hardware || !d.software;
  if (hardware) GTEST_SKIP() << "this machine has a hardware EGL device";
  const auto auto_context = EglContext::shared(RenderDevice{});
  const auto software_context = EglContext::shared(RenderDevice::parse("software"));
  EXPECT_EQ(auto_context->egl_device(), "surfaceless Mesa");
  EXPECT_EQ(auto_context->gl_renderer(), software_context->gl_renderer());

  const auto model = testing::model_with_links(
      {model::Link{}, model::Link{}});
  model::RobotModel scene = model;
  scene.links[1].visuals.push_back(testing::sphere_visual(0.05, {1.0, 0.2, 0.1, 1.0}, "paint"));
  const auto cam = PinholeCamera::from_hfov(160, 120, 50.0 * M_PI / 180.0);
  Eigen::Isometry3d ball = Eigen::Isometry3d::Identity();
  ball.translation() = Eigen::Vector3d(0.6, 0.05, 0.9);
  const std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity(), ball};
  RenderOptions on_auto, on_software;
  on_software.device = RenderDevice::parse("software");
  Renderer a(scene, on_auto), s(scene, on_software);
  EXPECT_EQ(&a.context(), auto_context.get());
  EXPECT_EQ(&s.context(), software_context.get());
  const cv::Mat image_a = a.render_color(cam, testing::look_at({0, 0, 1.0}, {0.6, 0.05, 0.9}), links);
  const cv::Mat image_s = s.render_color(cam, testing::look_at({0, 0, 1.0}, {0.6, 0.05, 0.9}), links);
  ASSERT_EQ(image_a.size(), image_s.size());
  EXPECT_EQ(cv::norm(image_a, image_s, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(image_a, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace eyehand::render
