// The robot model belongs to the rig: a top-level `model:` names the URDF for every
// backend (simulated, mock, hardware, replay), and tools read it through the rig.
#include "tests/rig/rig_test_support.h"

#include "model/robot_model.h"
#include "rig/load.h"
#include "tests/assets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace eyehand::rig::testing {
namespace {

using ::testing::HasSubstr;

TEST(RigModel, AMockRigWithAModelHasTheRobotsKinematicModel) {
  Rig rig(config_from_text("model: " + test::kRigUrdf + "\n" + mock_rig_yaml()));
  ASSERT_EQ(rig.config().model, std::filesystem::path(test::kRigUrdf).lexically_normal());
  const auto model = rig.model();
  // Against the URDF itself: the rig's model is the file's robot.
  EXPECT_EQ(model->name, model::load_urdf(test::kRigUrdf).name);
  EXPECT_TRUE(model->has_joint("head_pan_joint"));
  EXPECT_EQ(rig.model().get(), model.get()) << "loaded once and shared";
}

TEST(RigModel, TheSimBackendTakesTheRigsModelWhenItNamesNoUrdf) {
  const std::string yaml = "model: " + test::kRigUrdf + "\nbackends:\n  sim: {}\ncomponents:\n  arm: {backend: sim}\n";
  Rig rig(config_from_text(yaml));
  rig.configure();
  EXPECT_EQ(rig.arm().spec().size(), 7u);
}

TEST(RigModel, TwoDifferentUrdfsAreRefusedNamingTheKey) {
  const std::string other = std::string(EYEHAND_TEST_FIXTURES) + "/model/eyehand_test_arm/urdf/test_arm.urdf";
  const std::string yaml = "model: " + test::kRigUrdf + "\nbackends:\n  sim: {urdf: " + other + "}\ncomponents:\n  arm: {backend: sim}\n";
  EXPECT_THAT([&] { config_from_text(yaml); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("backends.sim.urdf")));
}

TEST(RigModel, ARigWithoutAModelSaysSo) {
  const RigConfig config = config_from_text(mock_rig_yaml());
  EXPECT_TRUE(config.model.empty());
  EXPECT_THAT([&] { model_urdf(config); }, ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("model:")));
}

TEST(RigModel, ARecordingReplaysWithTheRecordedRigsModel) {
  TempDir tmp("model_recording");
  const auto dir = tmp.path() / "recording";
  {
    Rig rig(config_from_text("model: " + test::kRigUrdf + "\n" + mock_rig_yaml()));
    rig.record_to(dir);
    rig.activate();
    ASSERT_TRUE(rig.step());
    rig.cleanup();
  }
  EXPECT_EQ(model_urdf(dir.string()), std::filesystem::path(test::kRigUrdf).lexically_normal());
  auto replay = open_rig(dir.string());
  EXPECT_TRUE(replay->model()->has_link("hand_led"));
}

}  // namespace
}  // namespace eyehand::rig::testing
