// `kill -9` at seeded random moments during `eyehand train --quick` and `eyehand
// reproduce --quick`: every file left is either temporary or whole and valid, the folder
// claims completeness (manifest.json) only with every file it lists in place, a later
// `evaluate --networks` refuses an interrupted folder, and a rerun with --force gives
// the same networks as a run that was never interrupted.
#include "learner/hebbian_io.h"
#include "tests/tools/kill.h"
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace eyehand::testing;

// The default rig with 320 x 240 eyes (same field of view): the quick protocols run in
// a third of the time and the hand is still seen at every distance they use.
fs::path write_small_rig(const fs::path& dir) {
  std::string yaml = read_text(fs::path(EYEHAND_ASSETS_DIR) / "rigs" / "sim.yaml");
  const auto set = [&yaml](const std::string& key, const std::string& value) {
    const auto at = yaml.find("    " + key + ": ");
    ASSERT_NE(at, std::string::npos) << key;
    yaml.replace(at, yaml.find('\n', at) - at, "    " + key + ": " + value);
  };
  set("width", "320"), set("height", "240"), set("fx", "343.1"), set("fy", "343.1"), set("cx", "159.5"), set("cy", "119.5");
  const auto model = yaml.find("model: ../");
  EXPECT_NE(model, std::string::npos);
  yaml.replace(model, 10, "model: " + (fs::path(EYEHAND_ASSETS_DIR) / "").string());
  const fs::path rig = dir / "small.yaml";
  std::ofstream(rig) << yaml;
  return rig;
}

// One published file is whole and valid for what its name says it is.
void expect_valid(const fs::path& file) {
  SCOPED_TRACE(file.string());
  const std::string ext = file.extension().string();
  std::string why;
  if (ext == ".ehn") {
    EXPECT_NO_THROW(eyehand::learner::load_hebbian(file.string()));
  } else if (ext == ".csv") {
    EXPECT_TRUE(csv_is_whole(file, &why)) << why;
  } else if (ext == ".json") {
    EXPECT_FALSE(nlohmann::json::parse(read_text(file), nullptr, false).is_discarded());
  } else if (ext == ".png") {
    EXPECT_FALSE(cv::imread(file.string(), cv::IMREAD_UNCHANGED).empty());
  } else if (ext == ".md") {
    EXPECT_FALSE(read_text(file).empty());
  } else {
    ADD_FAILURE() << "an output file of an unknown kind";
  }
}

// What an interrupted or finished run of train/reproduce leaves in `out`.
void expect_honest_outputs(const fs::path& out, const fs::path& scratch) {
  const auto files = published_files(out);
  for (const auto& f : files) expect_valid(out / f);
  const fs::path manifest = out / "manifest.json";
  if (!fs::exists(out)) return;  // killed before the folder was prepared
  if (!fs::exists(manifest)) {
    // No claim: and a later command does not take the folder either.
    const Result r = run("evaluate --networks " + quoted(out.string()) + " --out " + quoted((scratch / "eval").string()));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(out.string() + ": incomplete, no manifest.json"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(scratch / "eval")) << "refused before any robot time";
    return;
  }
  const auto m = nlohmann::json::parse(read_text(manifest));
  ASSERT_TRUE(m.value("complete", false));
  // It lists exactly what is there, each file at its size: nothing missing, nothing stale.
  std::map<std::string, std::uintmax_t> listed, present;
  for (const auto& f : m.at("files")) listed[f.at("path").get<std::string>()] = f.at("bytes").get<std::uintmax_t>();
  for (const auto& f : files)
    if (f != "manifest.json") present[f.generic_string()] = fs::file_size(out / f);
  EXPECT_EQ(listed, present);
  for (const char* net : {"stage1/network_he.ehn", "stage1/network_uniform.ehn", "stage2/network_he.ehn", "stage2/network_uniform.ehn"})
    EXPECT_EQ(listed.count(net), 1u) << net;
}

std::map<std::string, std::string> networks(const fs::path& out) {
  std::map<std::string, std::string> bytes;
  for (const char* net : {"stage1/network_he.ehn", "stage1/network_uniform.ehn", "stage2/network_he.ehn", "stage2/network_uniform.ehn"})
    bytes[net] = read_text(out / net);
  return bytes;
}

// Kills `command` `early` times at seeded moments before its first file appears, and
// `writing` times while it writes its files: as soon as a seeded number of them is there
// (the moments of the writes vary with the machine's load more than the writes last),
// then a seeded few milliseconds later. Then reruns it to completion.
void kill_and_rerun(const std::string& command, std::uint64_t seed, int early, int writing) {
  TempDir tmp("kill_" + command);
  const fs::path out = tmp.path() / "out", reference = tmp.path() / "reference", rig = write_small_rig(tmp.path());
  auto args_for = [&](const fs::path& dir) {
    return std::vector<std::string>{command, "--quick", "--rig", rig.string(), "--seed", "7", "--force", "--out", dir.string()};
  };
  const RunTimes whole = time_whole_run(args_for(reference), tmp.path() / "reference.log", reference);
  ASSERT_GE(whole.first_file.count(), 0) << "the reference run wrote nothing";
  expect_honest_outputs(reference, tmp.path());
  const int files = static_cast<int>(published_files(reference).size());
  std::vector<KillAt> kills;
  for (const auto m : kill_moments(seed, early, whole.total / 20, whole.first_file * 9 / 10)) kills.push_back(KillAt::moment(m));
  std::mt19937_64 rng(seed + 1);
  for (int i = 0; i < writing; ++i)
    kills.push_back(KillAt::on_files(out, std::uniform_int_distribution<int>(1, files - 2)(rng),
                                     std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 20)(rng))));
  int killed = 0;
  for (const auto& at : kills) {
    const std::string when = at.files ? std::to_string(at.files) + " files + " + std::to_string(at.then.count()) + " ms"
                                      : std::to_string(at.after.count()) + " ms";
    SCOPED_TRACE("killed after " + when + " of a " + std::to_string(whole.total.count()) + " ms run of " +
                 std::to_string(files) + " files, the first after " + std::to_string(whole.first_file.count()) + " ms");
    const bool k = run_and_kill(args_for(out), at, tmp.path() / "killed.log");
    killed += k;
    std::printf("%s after %s: %zu files published, manifest %s\n", k ? "killed" : "finished", when.c_str(),
                published_files(out).size(), fs::exists(out / "manifest.json") ? "present" : "absent");
    expect_honest_outputs(out, tmp.path());
  }
  // A kill on the last few files may come after the run ended; most must not.
  EXPECT_GT(killed, (early + writing) / 2) << "runs finished before their kills";
  // A rerun over the remains finishes, is complete, and trained what an uninterrupted run trained.
  time_whole_run(args_for(out), tmp.path() / "rerun.log");
  expect_honest_outputs(out, tmp.path());
  ASSERT_TRUE(fs::exists(out / "manifest.json"));
  EXPECT_TRUE(networks(out) == networks(reference)) << "the rerun's networks differ from an uninterrupted run's";
}

// train writes its files after both collections, between trainings: a long window.
TEST(KillNine, TrainNeverClaimsWhatItLacksAndRerunsCleanly) { kill_and_rerun("train", 20261601, 1, 2); }

// reproduce writes everything in its last seconds; the train test covers early kills.
TEST(KillNine, ReproduceNeverClaimsWhatItLacksAndRerunsCleanly) { kill_and_rerun("reproduce", 20261602, 0, 2); }


}  // namespace
