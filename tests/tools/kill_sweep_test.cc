// `kill -9` at seeded random moments during `eyehand sweep` (local runner, the pointing
// experiment on a tiny data set: seconds a point), each time resuming the same folder:
// a point folder without `.partial` is always complete and valid, no killed child is
// recorded as a failed point, finished points are never redone, index.csv lists only
// what the folders say, and the finished sweep equals one that was never interrupted.
#include "tests/csv_rows.h"
#include "tests/tools/kill.h"
#include "tests/tools/program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace eyehand::testing;

std::vector<eyehand::testing::CsvRow> read_index(const fs::path& dir) {
  return eyehand::testing::read_csv_rows(dir / "index.csv");
}

bool parses(const fs::path& file) { return !nlohmann::json::parse(read_text(file), nullptr, false).is_discarded(); }

// What a killed (or finished) sweep leaves in `dir`; `done` gets the finished points' ids.
void expect_honest_sweep(const fs::path& dir, std::vector<std::string>& done) {
  done.clear();
  if (fs::exists(dir / "sweep.json")) {
    EXPECT_TRUE(parses(dir / "sweep.json"));
  }
  if (!fs::exists(dir / "points")) return;
  for (const auto& e : fs::directory_iterator(dir / "points")) {
    const fs::path p = e.path();
    if (p.extension() == ".partial" || p.extension() == ".lock") continue;  // redone / a lock, never read as results
    SCOPED_TRACE(p.string());
    ASSERT_TRUE(e.is_directory());
    ASSERT_TRUE(fs::exists(p / "status.json")) << "a point folder without its status";
    const auto status = nlohmann::json::parse(read_text(p / "status.json"));
    EXPECT_EQ(status.at("status"), "done") << "the killed sweep's child recorded as a failure: " << status.dump();
    EXPECT_TRUE(fs::exists(p / "config.yaml"));
    EXPECT_TRUE(fs::exists(p / "log.txt"));
    EXPECT_TRUE(parses(p / "metrics.json"));
    EXPECT_TRUE(parses(p / "run" / "metrics.json"));
    EXPECT_EQ(nlohmann::json::parse(read_text(p / "metrics.json")), nlohmann::json::parse(read_text(p / "run" / "metrics.json")));
    EXPECT_FALSE(read_text(p / "run" / "report.md").empty());
    for (const auto& f : published_files(p / "run")) {
      std::string why;
      if (f.extension() == ".csv") {
        EXPECT_TRUE(csv_is_whole(p / "run" / f, &why)) << f << ": " << why;
      } else if (f.extension() == ".png") {
        EXPECT_FALSE(cv::imread((p / "run" / f).string()).empty()) << f;
      }
    }
    done.push_back(p.filename().string());
  }
  if (fs::exists(dir / "index.csv")) {
    for (const auto& row : read_index(dir)) {
      if (row.at("status") != "done") continue;
      EXPECT_TRUE(fs::exists(dir / "points" / row.at("id") / "status.json")) << row.at("id") << " listed as done";
    }
  }
}

std::size_t finished_points(const fs::path& dir) {
  std::vector<std::string> done;
  expect_honest_sweep(dir, done);
  return done.size();
}

TEST(KillNine, SweepNeverClaimsWhatItLacksAndResumes) {
  TempDir tmp("kill_sweep");
  const fs::path data = tmp.path() / "data";
  const Result collected = run("pointing collect --samples 140 --seed 5 --out " + quoted(data.string()));
  ASSERT_EQ(collected.exit_code, 0) << collected.output;
  const fs::path plan = tmp.path() / "plan.yaml";
  std::ofstream(plan) << "experiment: pointing reproduce\nsettings: {restarts: 1}\nlist:\n  - {data: " << data.string()
                      << "}\nseeds: [1, 2, 3, 4]\n";
  const fs::path dir = tmp.path() / "killed", clean = tmp.path() / "clean";
  auto args_for = [&](const fs::path& out) { return std::vector<std::string>{"sweep", plan.string(), "--out", out.string()}; };
  const auto whole = time_whole_run(args_for(clean), tmp.path() / "clean.log").total;
  ASSERT_EQ(finished_points(clean), 4u);

  std::map<std::string, fs::file_time_type> finished;  // status.json of every point finished so far
  int killed = 0;
  for (const auto moment : kill_moments(20261603, 4, whole / 20, whole * 6 / 10)) {
    SCOPED_TRACE("killed after " + std::to_string(moment.count()) + " ms of a " + std::to_string(whole.count()) + " ms sweep");
    killed += run_and_kill(args_for(dir), KillAt::moment(moment), tmp.path() / "killed.log");
    for (const auto& [id, written] : finished)
      EXPECT_EQ(fs::last_write_time(dir / "points" / id / "status.json"), written) << id << " was redone";
    std::vector<std::string> done;
    expect_honest_sweep(dir, done);
    for (const auto& id : done)
      if (!finished.count(id)) finished[id] = fs::last_write_time(dir / "points" / id / "status.json");
  }
  EXPECT_GT(killed, 0) << "no run was interrupted: the moments are too late for this machine";

  // The resumed sweep finishes the rest and gives what the uninterrupted one gave.
  time_whole_run(args_for(dir), tmp.path() / "resumed.log");
  for (const auto& [id, written] : finished)
    EXPECT_EQ(fs::last_write_time(dir / "points" / id / "status.json"), written) << id << " was redone";
  EXPECT_EQ(finished_points(dir), 4u);
  const auto a = read_index(dir), b = read_index(clean);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].at("status"), "done");
    for (const auto& [column, value] : a[i]) {
      if (column.find("_cm") != std::string::npos) {
        EXPECT_EQ(value, b[i].at(column)) << a[i].at("id") << " " << column;
      }
    }
  }
  EXPECT_FALSE(read_text(dir / "summary.md").empty());
}

}  // namespace
