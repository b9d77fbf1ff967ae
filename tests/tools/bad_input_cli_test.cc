// Bad input through the program as a user gives it: numbers that used to wrap around,
// misspelt options, --force on a folder holding the run's input, two runs into one
// folder, a dump that wrote nothing and said so with exit 0, URDFs that crashed `info`.
#include "rig/output_folder.h"
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace bad_input_cli {
namespace {

using namespace eyehand::testing;
namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void write(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string mock_rig(const std::string& camera_faults = "") {
  return "name: cli-mock\nseed: 7\ntick: 0.04\ncomponents:\n  arm: {backend: mock}\n  head: {backend: mock}\n"
         "  stereo: {backend: mock, width: 64, height: 48, fx: 70, fy: 70" +
         (camera_faults.empty() ? std::string() : ", faults: {" + camera_faults + "}") + "}\n";
}

TEST(CliBadInput, SeedsThatUsedToWrapAroundOrBecomeZeroAreRefused) {
  TempDir tmp("cli_seed");
  const std::string out = quoted((tmp.path() / "o").string());
  for (const std::string bad : {"-1", "18446744073709551616", "''"}) {
    const Result r = run("sim --seconds 1 --out " + out + " --seed " + bad);
    EXPECT_NE(r.exit_code, 0) << bad << ": " << r.output;
    EXPECT_TRUE(has(r.output, "expected a seed, an integer in [0, 18446744073709551615]")) << bad << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "o"));
}

TEST(CliBadInput, NumbersWithoutAnUpperBoundBefore) {
  TempDir tmp("cli_bounds");
  const std::string out = " --out " + quoted((tmp.path() / "o").string());
  const Result every = run("dump --every 100000000" + out);
  EXPECT_TRUE(has(every.output, "expected an integer in [1, 10000], got '100000000'")) << every.output;
  const Result noise = run("pointing collect --detection-noise 1e300" + out);
  EXPECT_TRUE(has(noise.output, "expected a number in [0, 100] px, got '1e300'")) << noise.output;
  const Result baud = run("emulate ptu --baud 0");  // silently ran at 9600
  EXPECT_TRUE(has(baud.output, "expected an integer in [50, 4000000], got '0'")) << baud.output;
  const Result twin = run("twin --seconds 0" + out);  // never stopped
  EXPECT_TRUE(has(twin.output, "expected an integer in [1, 1000000], got '0'")) << twin.output;
  const Result late = run("emulate ptu --late -1");  // printed DBL_MAX as 309 digits
  EXPECT_TRUE(has(late.output, "--late: expected a number in [0, 60] s, got '-1'")) << late.output;
  EXPECT_LT(late.output.size(), 200u) << late.output;
  for (const Result& r : {every, noise, baud, twin, late}) EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "o"));
}

TEST(CliBadInput, AMisspeltOptionIsNamedWithTheNearestOne) {
  const Result r = run("dump --rgi x --out y");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.output, "unknown option '--rgi' for 'dump' (did you mean '--rig'?)")) << r.output;
  const Result sub = run("pointing collect --sampels 3 --out y");
  EXPECT_TRUE(has(sub.output, "unknown option '--sampels' for 'collect' (did you mean '--samples'?)")) << sub.output;
  EXPECT_FALSE(fs::exists("y"));
}

TEST(CliBadInput, HelpShowsNoRawDefaults) {
  // twin's negated flag showed "{false}"; pointing collect has flags and defaults of every kind.
  for (const char* command : {"twin", "pointing collect"}) {
    const Result r = run(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_FALSE(has(r.output, "{false}") || has(r.output, "{true}")) << command << ":\n" << r.output;
  }
}

TEST(CliBadInput, ForceNeverDeletesWhatTheRunReads) {
  TempDir tmp("cli_force");
  const fs::path d = tmp.path() / "d";
  fs::create_directories(d / "stage1");
  write(d / "stage1" / "network_he.ehn", "networks");
  write(d / "rig.yaml", mock_rig());
  const std::string D = quoted(d.string());
  const Result evaluate = run("evaluate --networks " + D + " --out " + D + " --force");
  EXPECT_TRUE(has(evaluate.output, "an input of this run")) << evaluate.output;
  const Result pointing = run("pointing reproduce --data " + D + " --out " + D + " --force");
  EXPECT_TRUE(has(pointing.output, "an input of this run")) << pointing.output;
  const Result dump = run("dump --rig " + D + " --out " + D + " --force");
  EXPECT_TRUE(has(dump.output, "an input of this run")) << dump.output;
  const Result rig_folder = run("dump --rig " + quoted((d / "rig.yaml").string()) + " --out " + D + " --force");
  EXPECT_TRUE(has(rig_folder.output, "holds '" + (d / "rig.yaml").string() + "'")) << rig_folder.output;
  const Result record = run("dump --rig " + quoted((d / "rig.yaml").string()) + " --out " +
                            quoted((tmp.path() / "x").string()) + " --record " + quoted((tmp.path() / "x").string()));
  EXPECT_TRUE(has(record.output, "must be a folder apart from --out")) << record.output;
  for (const Result& r : {evaluate, pointing, dump, rig_folder, record}) EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(d / "stage1" / "network_he.ehn"), "networks") << "the input survives";
  EXPECT_TRUE(fs::exists(d / "rig.yaml"));
  EXPECT_FALSE(fs::exists(tmp.path() / "x")) << "a failed command leaves no empty folder it created";
}

// `eyehand ARGS...` started in the background, in a process group of its own.
pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv{const_cast<char*>(EYEHAND_PROGRAM)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(EYEHAND_PROGRAM, argv.data());
    ::_exit(127);
  }
  return pid;
}

void expect_second_run_refused(const std::string& command, const std::string& rig_flag) {
  TempDir tmp("cli_two_writers");
  const fs::path out = tmp.path() / "out";
  std::vector<std::string> args;
  std::istringstream words(command);
  for (std::string w; words >> w;) args.push_back(w);
  args.insert(args.end(), {"--out", out.string()});
  const pid_t first = start(args);
  ASSERT_GT(first, 0);
  // The first run takes the lock before it opens its rig: wait for it to hold the folder.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (eyehand::rig::flock_holder(out) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const long holder = eyehand::rig::flock_holder(out);
  const Result second = run(command + rig_flag + " --out " + quoted(out.string()));
  ::kill(-first, SIGKILL);
  ::waitpid(first, nullptr, 0);
  EXPECT_EQ(holder, first) << command;
  EXPECT_NE(second.exit_code, 0) << second.output;
  EXPECT_TRUE(has(second.output, "in use by another run (process " + std::to_string(first) + ")")) << second.output;
}

TEST(CliBadInput, TwoTrainRunsIntoOneFolderTheSecondIsRefused) { expect_second_run_refused("train --quick", ""); }

TEST(CliBadInput, TwoPointingCollectsIntoOneFolderTheSecondIsRefused) {
  expect_second_run_refused("pointing collect --samples 491", "");
}

TEST(CliBadInput, ADumpThatWroteFewerFramesThanAskedExitsNonZero) {
  TempDir tmp("cli_dump_short");
  write(tmp.path() / "dropping.yaml", mock_rig("drop_probability: 1"));
  const fs::path out = tmp.path() / "out";
  const Result r = run("dump --frames 5 --rig " + quoted((tmp.path() / "dropping.yaml").string()) + " --out " +
                       quoted(out.string()));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto m = nlohmann::json::parse(read(out / "manifest.json"));
  const int written = m["frames"].get<int>();
  EXPECT_LT(written, 5) << "the camera drops every frame it may";
  EXPECT_TRUE(has(r.output, "dump: wrote " + std::to_string(written) + " of 5 frames")) << r.output;
  EXPECT_EQ(m["frames_requested"], 5);
  EXPECT_EQ(m["complete"], false);
  write(tmp.path() / "whole.yaml", mock_rig());
  const Result whole = run("dump --frames 5 --rig " + quoted((tmp.path() / "whole.yaml").string()) + " --out " +
                           quoted((tmp.path() / "whole").string()));
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(nlohmann::json::parse(read(tmp.path() / "whole" / "manifest.json"))["complete"], true);
}

TEST(CliBadInput, InfoOnATenThousandLinkChainUsesTheModelOnly) {
  TempDir tmp("cli_chain");
  std::string xml = "<robot name=\"chain\">\n";
  for (int i = 0; i < 10000; ++i) {
    xml += "<link name=\"l" + std::to_string(i) + "\"><inertial><mass value=\"0.25\"/>"
           "<inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/></inertial></link>\n";
  }
  for (int i = 1; i < 10000; ++i) {
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) +
           "\"/><child link=\"l" + std::to_string(i) +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  write(tmp.path() / "chain.urdf", xml + "</robot>\n");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run("info --json --rig " + quoted((tmp.path() / "chain.urdf").string()));
  // Generous: it takes a second or two; the physics world it used to build took minutes.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(0, 2000);
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["links"].size(), 10000u);
  EXPECT_DOUBLE_EQ(j["total_mass_kg"].get<double>(), 2500.0) << "the URDF's sum";
}

TEST(CliBadInput, AUrdfWithANanMassIsAnErrorNamingTheElement) {
  TempDir tmp("cli_nan");
  write(tmp.path() / "nan.urdf",
        "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"nan\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
        "iyz=\"0\" izz=\"1\"/></inertial><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link></robot>\n");
  const Result r = run("info --rig " + quoted((tmp.path() / "nan.urdf").string()));
  EXPECT_NE(r.exit_code, 0) << "exit 0 with a massless link before: " << r.output;
  EXPECT_TRUE(has(r.output, "link 'a': <mass> value='nan' must be finite and non-negative")) << r.output;
}

TEST(CliBadInput, SpecialFilesGivenAsTheRigAreRefusedByName) {
  const Result zero = run("info --rig /dev/zero");
  EXPECT_NE(zero.exit_code, 0);
  EXPECT_TRUE(has(zero.output, "/dev/zero: is a character device, not a regular file")) << zero.output;
  TempDir tmp("cli_fifo");
  const fs::path fifo = tmp.path() / "rig.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result r = run("info --rig " + quoted(fifo.string()));
  EXPECT_TRUE(has(r.output, "is a named pipe (FIFO), not a regular file")) << r.output;
}

}  // namespace
}  // namespace bad_input_cli
