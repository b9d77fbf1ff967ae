// Rig descriptions: the shipped ones parse; bad ones fail naming file, line and key.
#include "tests/rig/rig_test_support.h"

#include "rig/params.h"

namespace eyehand::rig::testing {
namespace {

std::string fixture(const std::string& name) { return std::string(EYEHAND_TEST_FIXTURES) + "/rig/" + name; }

// Configures the rig of `file` and returns the error (fails the test when none).
ConfigError config_error(const std::string& file) {
  try {
    Rig rig(load_rig_config(file));
    rig.configure();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << file << " was accepted";
  return ConfigError("", 0, "", "");
}

void expect_names(const ConfigError& e, const std::string& file, int line, const std::string& key) {
  const std::string what = e.what();
  EXPECT_EQ(e.file(), file) << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_NE(what.find(file + ":" + std::to_string(line) + ": " + key), std::string::npos) << what;
}

TEST(RigConfig, UnknownBackendNamesFileLineKeyAndTheKnownBackends) {
  const auto e = config_error(fixture("unknown_backend.yaml"));
  expect_names(e, fixture("unknown_backend.yaml"), 5, "components.arm.backend");
  EXPECT_NE(std::string(e.what()).find("unknown backend 'warp_drive'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("mock"), std::string::npos) << e.what();
}

TEST(RigConfig, MissingFieldNamesFileLineKey) {
  const auto e = config_error(fixture("missing_field.yaml"));
  expect_names(e, fixture("missing_field.yaml"), 7, "components.head.backend");
  EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
}

TEST(RigConfig, WrongTypeNamesFileLineKeyAndValue) {
  const auto e = config_error(fixture("wrong_type.yaml"));
  expect_names(e, fixture("wrong_type.yaml"), 7, "components.arm.time_constant");
  EXPECT_NE(std::string(e.what()).find("expected a number, got 'fast'"), std::string::npos) << e.what();
}

TEST(RigConfig, WrongTypeInAListNamesTheItem) {
  const auto e = config_error(fixture("wrong_type_list.yaml"));
  expect_names(e, fixture("wrong_type_list.yaml"), 6, "components.arm.joints");
  EXPECT_NE(std::string(e.what()).find("item 1"), std::string::npos) << e.what();
}

TEST(RigConfig, UnknownComponentKeyNamesFileLineKey) {
  const auto e = config_error(fixture("unknown_key.yaml"));
  expect_names(e, fixture("unknown_key.yaml"), 8, "components.head.time_constnat");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("time_constant"), std::string::npos) << "lists the known keys: " << e.what();
}

TEST(RigConfig, UnknownTopLevelKeyNamesFileLineKey) {
  const auto e = config_error(fixture("unknown_top_key.yaml"));
  expect_names(e, fixture("unknown_top_key.yaml"), 3, "seeed");
}

TEST(RigConfig, MalformedYamlNamesFileAndLine) {
  const auto e = config_error(fixture("malformed.yaml"));
  EXPECT_EQ(e.file(), fixture("malformed.yaml"));
  EXPECT_GT(e.line(), 0) << e.what();
  EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
}

TEST(RigConfig, MissingComponentsIsNamed) {
  const auto e = config_error(fixture("missing_components.yaml"));
  EXPECT_EQ(e.key(), "components") << e.what();
}

TEST(RigConfig, MissingFileIsNamed) {
  try {
    (void)rig_config_for(fixture("no_such_rig.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_rig.yaml"), std::string::npos);
  }
}

TEST(RigConfig, ShippedRigsParse) {
  for (const char* name : {"sim.yaml", "mock.yaml", "replay_example.yaml", "hw_example.yaml"}) {
    const std::string file = std::string(EYEHAND_ASSETS_DIR) + "/rigs/" + name;
    RigConfig cfg = load_rig_config(file);
    EXPECT_EQ(cfg.tick_seconds, 0.040) << name;
    EXPECT_NE(cfg.find("arm"), nullptr) << name;
    EXPECT_NE(cfg.find("stereo"), nullptr) << name;
    EXPECT_EQ(cfg.find("stereo")->kind, ComponentKind::kStereoCamera) << name;
  }
}

TEST(RigConfig, ShippedMockRigRuns) {
  auto rig = open_rig(std::string(EYEHAND_ASSETS_DIR) + "/rigs/mock.yaml");
  rig->activate();
  Observation obs;
  ASSERT_TRUE(rig->step());
  ASSERT_TRUE(rig->observe(obs));
  EXPECT_EQ(obs.frame.left.cols, 640);
}

TEST(RigConfig, HardwareExampleDiffersFromSimOnlyInBackendLines) {
  const RigConfig sim = load_rig_config(std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml");
  const RigConfig hw = load_rig_config(std::string(EYEHAND_ASSETS_DIR) + "/rigs/hw_example.yaml");
  ASSERT_EQ(sim.components.size(), hw.components.size());
  for (std::size_t i = 0; i < sim.components.size(); ++i) {
    EXPECT_EQ(sim.components[i].name, hw.components[i].name);
    EXPECT_EQ(sim.components[i].kind, hw.components[i].kind);
  }
  EXPECT_EQ(sim.tick_seconds, hw.tick_seconds);
  // Its devices run in tests/rig/devices/hw_example_test.cc, against their emulators.
}

TEST(RigConfig, SeedDerivationIsStableAndSeparatesNames) {
  EXPECT_EQ(derive_seed(1, "arm"), derive_seed(1, "arm"));
  EXPECT_NE(derive_seed(1, "arm"), derive_seed(1, "head"));
  EXPECT_NE(derive_seed(1, "arm"), derive_seed(2, "arm"));
}

TEST(RigConfig, TickIsPartOfTheRigSpec) {
  auto cfg = config_from_text("tick: 0.02\ncomponents:\n  arm: {backend: mock}\n");
  Rig rig(cfg);
  EXPECT_EQ(rig.tick_seconds(), 0.02);
  rig.activate();
  ASSERT_TRUE(rig.step());
  ASSERT_NE(rig.clock(), nullptr);
  EXPECT_EQ(rig.clock()->now_ns(), 20'000'000);
  EXPECT_THROW(config_from_text("tick: -1\ncomponents:\n  arm: {backend: mock}\n"), ConfigError);
}

TEST(RigConfig, BareUrdfIsASimulatedRigWithDefaults) {
  auto rig = open_rig(std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf");
  EXPECT_EQ(rig->tick_seconds(), 0.040);
  EXPECT_EQ(rig->arm().spec().size(), 7u);
  EXPECT_EQ(rig->head().spec().names(), (std::vector<std::string>{"head_pan_joint", "head_tilt_joint"}));
  EXPECT_EQ(rig->stereo().spec().width, 640);
  EXPECT_DOUBLE_EQ(rig->stereo().spec().fx, 686.2);
  EXPECT_NEAR(rig->stereo().spec().baseline, 0.12, 1e-6);
  ASSERT_NE(rig->clock(), nullptr);
  ASSERT_NE(rig->target_placer(), nullptr);
  ASSERT_NE(rig->ground_truth(), nullptr);
}

TEST(RigConfig, SimSectionErrorsNameTheKey) {
  const std::string urdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  auto error_of = [&](const std::string& backend_lines, const std::string& arm_lines = "") {
    try {
      Rig rig(config_from_text("backends:\n  sim:\n    urdf: \"" + urdf + "\"\n" + backend_lines +
                               "components:\n  arm:\n    backend: sim\n" + arm_lines));
      rig.configure();
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of("    physics: {time_step: 0.003, substeps: 10}\n"), "backends.sim.physics.time_step");
  EXPECT_EQ(error_of("    render: {noise_stdev: 1}\n"), "backends.sim.render.noise_stdev");
  EXPECT_EQ(error_of("    initial: {no_joint: 1}\n"), "backends.sim.initial.no_joint");
  EXPECT_EQ(error_of("", "    joints: [arm_joint_1, hand_led_joint]\n"), "components.arm.joints");
}

}  // namespace
}  // namespace eyehand::rig::testing
