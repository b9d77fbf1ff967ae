// Rig descriptions: the shipped ones parse; bad ones fail naming file, line and key.
#include "tests/rig/rig_test_support.h"

#include "rig/params.h"
#include "rig/stamp.h"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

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

// Every random stream and every sweep point id depends on the seed hash's offset basis, so
// moving FNV-1a into model/core/fnv1a.h must not change it: these values are those of the
// earlier implementation, computed outside it (SplitMix64 of seed ^ FNV-1a from basis
// 1469598103934665603).
TEST(RigConfig, DerivedSeedsAreThoseOfEarlierReleases) {
  EXPECT_EQ(derive_seed(1, "arm"), 0x31348b73973e5449ull);
  EXPECT_EQ(derive_seed(42, "backend:mock"), 0xc89c0054e4528460ull);
  EXPECT_EQ(fnv1a64("foobar", 6, kSeedHashBasis), 0x88fad7c0a8ff07f2ull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);  // FNV-1a's published value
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
  EXPECT_NEAR(rig->stereo().spec().baseline_m, 0.12, 1e-6);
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

// Returns "LINE: KEY: what()" of the ConfigError that configuring `yaml` raises, or "accepted".
std::string configure_error(const std::string& yaml) {
  try {
    Rig rig(config_from_text(yaml));
    rig.configure();
  } catch (const ConfigError& e) {
    return std::to_string(e.line()) + ": " + e.key() + ": " + e.what();
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "accepted";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(RigConfig, DurationsOutsideTheirRangeAreRejectedAtParseTime) {
  const std::string arm = "components:\n  arm: {backend: mock}\n";
  for (const char* bad : {".inf", "-.inf", ".nan", "1e10", "-1"}) {
    const std::string e = configure_error(std::string("stale_tolerance: ") + bad + "\n" + arm);
    EXPECT_TRUE(has(e, "1: stale_tolerance: ")) << bad << " -> " << e;
    EXPECT_TRUE(has(e, "test.yaml:1: stale_tolerance")) << e;
  }
  EXPECT_EQ(configure_error("stale_tolerance: 3600\n" + arm), "accepted");
  EXPECT_TRUE(has(configure_error("tick: .nan\n" + arm), "1: tick: ")) << configure_error("tick: .nan\n" + arm);
}

TEST(RigConfig, TimeConversionRefusesWhatAnInt64CannotHold) {
  EXPECT_EQ(seconds_to_ns(9.0e9), 9'000'000'000'000'000'000);
  EXPECT_THROW(seconds_to_ns(9.3e9), std::out_of_range);
  EXPECT_THROW(seconds_to_ns(std::numeric_limits<double>::infinity()), std::out_of_range);
  EXPECT_THROW(seconds_to_ns(std::nan("")), std::out_of_range);
}

TEST(RigConfig, CameraSizesHaveAnUpperBound) {
  const std::string e = configure_error("components:\n  arm: {backend: mock}\n  stereo:\n    backend: mock\n    width: 2000000000\n");
  EXPECT_TRUE(has(e, "5: components.stereo.width: ")) << e;
  EXPECT_TRUE(has(e, "16384")) << "states the accepted range: " << e;
  EXPECT_TRUE(has(configure_error("components:\n  arm: {backend: mock}\n  stereo: {backend: mock, height: 0}\n"),
                  "components.stereo.height"));
}

TEST(RigConfig, NonScalarComponentKeyIsNamed) {
  const std::string e = configure_error("components:\n  arm: {backend: mock}\n  [a, b]: {backend: mock}\n");
  EXPECT_TRUE(has(e, "3: components: ")) << e;
  EXPECT_TRUE(has(e, "a component name must be a plain string")) << e;
  EXPECT_FALSE(has(e, "bad conversion")) << e;
}

TEST(RigConfig, SimValuesAreCheckedAtConfigure) {
  const std::string urdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  auto sim = [&](const std::string& lines) {
    return configure_error("backends:\n  sim:\n    urdf: \"" + urdf + "\"\n" + lines + "components:\n  arm:\n    backend: sim\n");
  };
  const std::string nan = sim("    initial: {arm_joint_2: .nan}\n");
  EXPECT_TRUE(has(nan, "test.yaml:4: backends.sim.initial.arm_joint_2: ")) << nan;
  EXPECT_TRUE(has(nan, "finite")) << nan;
  const std::string rgba = sim("    target: {rgba: [2, 0, 0, 1]}\n");
  EXPECT_TRUE(has(rgba, "4: backends.sim.target.rgba: ")) << rgba;
  EXPECT_TRUE(has(rgba, "item 0")) << rgba;
  EXPECT_TRUE(has(sim("    target: {rgba: [0, 0, 0, -0.1]}\n"), "item 3")) << sim("    target: {rgba: [0, 0, 0, -0.1]}\n");
  EXPECT_EQ(sim("    target: {rgba: [1, 0, 0, 1]}\n"), "accepted");
  const std::string key = sim("    initial: {[x]: 1}\n");
  EXPECT_TRUE(has(key, "backends.sim.initial")) << key;
  EXPECT_FALSE(has(key, "bad conversion")) << key;
}

// render.device reaches the renderer: the software device is used and reported in the
// backend's info; a word that is no device is a ConfigError naming the key; an index EGL
// does not have is refused at configure with the devices listed.
TEST(RigConfig, RenderDeviceIsCheckedAndReported) {
  const std::string urdf = std::string(EYEHAND_ASSETS_DIR) + "/urdf/eyehand_rig.urdf";
  auto yaml = [&](const std::string& device) {
    return "backends:\n  sim:\n    urdf: \"" + urdf + "\"\n    render: {device: " + device +
           "}\ncomponents:\n  arm: {backend: sim}\n  stereo: {backend: sim, width: 64, height: 48}\n";
  };
  {
    Rig rig(config_from_text(yaml("software")));
    rig.configure();
    const auto info = nlohmann::json::parse(rig.backend_info_json());
    const auto& render = info.at("sim").at("render");
    EXPECT_EQ(render.at("device_requested"), "software") << render.dump();
    EXPECT_TRUE(has(render.at("egl_device").get<std::string>(), ": software")) << render.dump();
    EXPECT_TRUE(has(render.at("gl_renderer").get<std::string>(), "llvmpipe")) << render.dump();
    EXPECT_FALSE(render.at("gl_vendor").get<std::string>().empty());
    rig.cleanup();
  }
  const std::string word = configure_error(yaml("gpu"));
  EXPECT_TRUE(has(word, "4: backends.sim.render.device: ")) << word;
  EXPECT_TRUE(has(word, "'gpu'")) << word;
  const std::string index = configure_error(yaml("99"));
  EXPECT_TRUE(has(index, "render device 99: no such EGL device")) << index;
  EXPECT_TRUE(has(index, "0: software")) << index;
}

// YAML forbids a key twice in one map; yaml-cpp would read the first and drop the other.
TEST(RigConfig, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  const std::string text = mock_rig_yaml();
  const std::string twice = text + "    fx: 200\n";  // the stereo section (last) gets a second fx
  try {
    config_from_text(twice, "twice.yaml");
    FAIL() << "accepted a key given twice";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("components.stereo.fx: given twice (first on line"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("twice.yaml:"));
  }
  EXPECT_NO_THROW(config_from_text(text));
  EXPECT_THROW(config_from_text("name: a\nname: b\ncomponents: {arm: {backend: mock}}\n"), ConfigError);
}

}  // namespace
}  // namespace eyehand::rig::testing
