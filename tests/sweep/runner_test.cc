// Sweeps run for real: the eyehand program as every point's child process, on a tiny data
// set (the pointing experiment trained from a collected data set, one restart per learner:
// seconds a point). Checked against the same subcommand run directly, after a failing
// point, after kill -9, and on a terminal.
#include "tests/csv_rows.h"
#include "tests/assets.h"
#include "tools/protocols/paper_figures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

namespace {

namespace fs = std::filesystem;
const std::string kProgram = EYEHAND_PROGRAM;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

int run(const std::string& args, const fs::path& log) {
  const int st = std::system((kProgram + " " + args + " > " + log.string() + " 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<eyehand::testing::CsvRow> read_index(const fs::path& dir) {
  return eyehand::testing::read_csv_rows(dir / "index.csv");
}

class SweepRunner : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("eyehand_sweep_runner_" + std::to_string(::getpid()));
    fs::create_directories(root_);
    data_ = root_ / "data";
    ASSERT_EQ(run("pointing collect --samples 140 --seed 5 --out " + data_.string(), root_ / "collect.log"), 0)
        << read_text(root_ / "collect.log");
    bad_data_ = root_ / "bad_data";
    fs::create_directories(bad_data_);
    write_text(bad_data_ / "samples.csv", "not,a,data,set\n1,2\n");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  fs::path plan(const std::string& name, const std::string& extra) {
    const fs::path p = root_ / (name + ".yaml");
    write_text(p, "experiment: pointing reproduce\nsettings: {restarts: 1}\n" + extra);
    return p;
  }
  std::string data_list() { return "list:\n  - {data: " + data_.string() + "}\n"; }

  static fs::path root_, data_, bad_data_;
};
fs::path SweepRunner::root_, SweepRunner::data_, SweepRunner::bad_data_;

TEST_F(SweepRunner, LocalSweepGivesWhatTheSubcommandGivesDirectly) {
  const fs::path dir = root_ / "local";
  const fs::path p = plan("local", data_list() + "seeds: [1, 2]\n");
  ASSERT_EQ(run("sweep " + p.string() + " --out " + dir.string() + " --jobs 2", root_ / "local.log"), 0)
      << read_text(root_ / "local.log");
  EXPECT_EQ(read_text(root_ / "local.log").find("ETA"), std::string::npos) << "progress drawn into a pipe";
  const auto rows = read_index(dir);
  ASSERT_EQ(rows.size(), 2u);
  // The same point run by hand, outside any sweep.
  const fs::path direct = root_ / "direct";
  ASSERT_EQ(run("pointing reproduce --restarts 1 --seed 2 --rig " + fs::weakly_canonical(eyehand::test::kSimRig).string() + " --data " +
                    data_.string() + " --out " + direct.string(),
                root_ / "direct.log"),
            0)
      << read_text(root_ / "direct.log");
  const auto metrics = nlohmann::json::parse(read_text(direct / "metrics.json"));
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "done");
    const fs::path point = dir / "points" / row.at("id");
    EXPECT_TRUE(fs::exists(point / "config.yaml"));
    EXPECT_TRUE(fs::exists(point / "log.txt"));
    EXPECT_TRUE(fs::exists(point / "run" / "report.md"));
    EXPECT_FALSE(fs::exists(dir / "points" / (row.at("id") + ".partial")));
    if (row.at("seed") != "2") continue;
    for (const char* learner : {"mlp", "elm", "src", "hebbian"}) {
      const double expected = metrics["table1"][learner]["test"]["hand"]["mean"].get<double>();
      char text[40];
      std::snprintf(text, sizeof text, "%.17g", expected);
      EXPECT_EQ(row.at(std::string(learner) + "_hand_cm"), text) << learner;
    }
  }
  const std::string summary = read_text(dir / "summary.md");
  EXPECT_NE(summary.find("| mlp_hand_cm | cm |"), std::string::npos) << summary;
  // The summary's mean and sample standard deviation over the two seeds, from the index.
  const double a = std::stod(rows[0].at("mlp_hand_cm")), b = std::stod(rows[1].at("mlp_hand_cm"));
  char line[128];
  std::snprintf(line, sizeof line, "| mlp_hand_cm | cm | %.3f | %.3f | 2 | %.4f |", 0.5 * (a + b), std::abs(a - b) / std::sqrt(2.0),
                eyehand::protocols::kPaperTable1Mlp.hand.test.mean);
  EXPECT_NE(summary.find(line), std::string::npos) << line << "\n" << summary;

  // status and collect read the folder alone.
  EXPECT_EQ(run("sweep status " + dir.string(), root_ / "status.log"), 0);
  EXPECT_NE(read_text(root_ / "status.log").find("2 points: 2 done, 0 failed"), std::string::npos) << read_text(root_ / "status.log");

  // On a terminal the progress line is drawn (here: the sweep is finished, nothing reruns).
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(kProgram.c_str(), kProgram.c_str(), "sweep", p.c_str(), "--out", dir.c_str(), nullptr);
    ::_exit(127);
  }
  std::string tty;
  char buf[512];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) tty.append(buf, static_cast<std::size_t>(n));
  int st = 0;
  ::waitpid(pid, &st, 0);
  ::close(master);
  EXPECT_NE(tty.find("2/2 done, 0 running, 0 failed, ETA 0s"), std::string::npos) << tty;
  EXPECT_NE(tty.find("0 run now"), std::string::npos) << tty;
}

TEST_F(SweepRunner, FailedPointIsRecordedAndTheOthersFinish) {
  const fs::path dir = root_ / "failing";
  const fs::path p = plan("failing", data_list() + "  - {data: " + bad_data_.string() + "}\nseeds: [3]\n");
  EXPECT_EQ(run("sweep " + p.string() + " --out " + dir.string() + " --jobs 2", root_ / "failing.log"), 1)
      << read_text(root_ / "failing.log");
  const auto rows = read_index(dir);
  ASSERT_EQ(rows.size(), 2u);
  std::string failed_id;
  for (const auto& row : rows) {
    if (row.at("data") == data_.string()) {
      EXPECT_EQ(row.at("status"), "done");
      EXPECT_FALSE(row.at("src_hand_cm").empty());
    } else {
      failed_id = row.at("id");
      EXPECT_EQ(row.at("status"), "failed");
      EXPECT_EQ(row.at("exit_status"), "1");
      EXPECT_NE(row.at("error").find("exit status 1"), std::string::npos) << row.at("error");
      EXPECT_NE(row.at("error").find("bad_data"), std::string::npos) << "the child's own message names the file: " << row.at("error");
      EXPECT_TRUE(row.at("src_hand_cm").empty());
    }
  }
  ASSERT_FALSE(failed_id.empty());
  EXPECT_NE(read_text(dir / "summary.md").find("## Failed points"), std::string::npos);
  // A restart keeps the recorded failure; --retry-failed runs it again.
  const fs::path status = dir / "points" / failed_id / "status.json";
  const auto recorded = fs::last_write_time(status);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(run("sweep " + p.string() + " --out " + dir.string(), root_ / "failing2.log"), 1);
  EXPECT_EQ(fs::last_write_time(status), recorded);
  EXPECT_NE(read_text(root_ / "failing2.log").find("0 run now"), std::string::npos) << read_text(root_ / "failing2.log");
  EXPECT_EQ(run("sweep " + p.string() + " --out " + dir.string() + " --retry-failed", root_ / "failing3.log"), 1);
  EXPECT_NE(fs::last_write_time(status), recorded);
  EXPECT_NE(read_text(root_ / "failing3.log").find("1 run now"), std::string::npos) << read_text(root_ / "failing3.log");
}

// Drops the wall-clock fields (`seconds`, `wall_s`, `collect_s`, `train_s`) at any depth:
// they differ from run to run, and report.md, which prints them, is left out.
void drop_timing(nlohmann::json& j) {
  if (j.is_object()) {
    for (const char* timing : {"seconds", "wall_s", "collect_s", "train_s"}) j.erase(timing);
    for (auto& item : j.items()) drop_timing(item.value());
  } else if (j.is_array()) {
    for (auto& value : j) drop_timing(value);
  }
}

// Every file a point's run wrote, by its path inside the point folder: JSON without its
// timing, and the sweep's own folder (which the command lines and paths name) as "SWEEP".
std::map<std::string, std::string> point_outputs(const fs::path& sweep, const fs::path& point) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(point / "run")) {
    if (!e.is_regular_file() || e.path().filename() == "report.md") continue;
    std::string text = read_text(e.path());
    if (e.path().extension() == ".json") {
      auto j = nlohmann::json::parse(text);
      drop_timing(j);
      text = j.dump(1);
    }
    for (std::size_t at = text.find(sweep.string()); at != std::string::npos; at = text.find(sweep.string(), at))
      text.replace(at, sweep.string().size(), "SWEEP");
    out[fs::relative(e.path(), point).string()] = text;
  }
  return out;
}

// Several points in one worker process (its EGL context, loaded meshes and thread pools
// kept from point to point) against a process per point on half the threads: every file
// of every point is the same, rendered data included.
TEST_F(SweepRunner, PointsInOneWorkerGiveWhatAProcessPerPointGives) {
  const fs::path p = root_ / "workers.yaml";
  write_text(p, "experiment: pointing reproduce\nsettings: {restarts: 1, samples: 12}\nseeds: [1, 2]\n");
  const fs::path shared = root_ / "one_worker", own = root_ / "own_process";
  ASSERT_EQ(run("sweep " + p.string() + " --out " + shared.string() + " --jobs 1", root_ / "one_worker.log"), 0)
      << read_text(root_ / "one_worker.log");
  ASSERT_EQ(run("sweep " + p.string() + " --out " + own.string() + " --jobs 2 --points-per-worker 1", root_ / "own.log"), 0)
      << read_text(root_ / "own.log");
  const auto rows = read_index(shared);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.at("status"), "done") << row.at("error");
    const auto a = point_outputs(shared, shared / "points" / row.at("id"));
    const auto b = point_outputs(own, own / "points" / row.at("id"));
    ASSERT_TRUE(a.count("run/data/samples.csv")) << "the point collected (rendered) its own data";
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [file, text] : a) EXPECT_TRUE(b.count(file) && b.at(file) == text) << row.at("id") << ": " << file;
  }
}

// Processes whose command line mentions `needle` (an orphaned point would).
int processes_mentioning(const std::string& needle) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string cmdline = read_text(entry.path() / "cmdline");
    if (cmdline.find(needle) != std::string::npos) ++count;
  }
  return count;
}

TEST_F(SweepRunner, KilledSweepRestartsWhereItStopped) {
  fs::path dir;
  const fs::path p = plan("killed", data_list() + "seeds: [1, 2, 3]\n");
  auto finished = [&] {
    int done = 0, partial = 0;
    if (fs::exists(dir / "points"))
      for (const auto& e : fs::directory_iterator(dir / "points")) {
        if (e.path().extension() == ".partial") ++partial;
        else if (fs::exists(e.path() / "status.json")) ++done;
      }
    return std::make_pair(done, partial);
  };
  // Wait for one finished point and the next one under way, then kill -9 the sweep. The
  // point in flight can finish between the look and the kill (a descheduled test on a busy
  // machine), leaving none half-written: then the sweep is run again from the start, in a
  // new folder, up to three times.
  int done_before = 0, partial_before = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    dir = root_ / ("killed" + std::to_string(attempt));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null_fd = ::open("/dev/null", O_WRONLY);
      ::dup2(null_fd, STDOUT_FILENO);
      ::execl(kProgram.c_str(), kProgram.c_str(), "sweep", p.c_str(), "--out", dir.c_str(), "--jobs", "1", nullptr);
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!(finished().first >= 1 && finished().second >= 1) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int st = 0;
    ::waitpid(pid, &st, 0);
    std::tie(done_before, partial_before) = finished();
    if (partial_before == 1) break;
  }
  ASSERT_GE(done_before, 1);
  ASSERT_LE(done_before, 2);
  ASSERT_EQ(partial_before, 1) << "the point in flight is left half-written";
  // Its child died with the sweep: nothing keeps writing into the folder. A killed process
  // is gone only when the call it is in returns (an fsync on a loaded disk can take
  // seconds), so it gets up to 10 s; an orphan that carried on would run for longer.
  for (int i = 0; i < 1000 && processes_mentioning((dir / "points").string()) > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(processes_mentioning((dir / "points").string()), 0);

  std::map<std::string, fs::file_time_type> kept;
  for (const auto& e : fs::directory_iterator(dir / "points"))
    if (fs::exists(e.path() / "status.json")) kept[e.path().filename()] = fs::last_write_time(e.path() / "status.json");
  ASSERT_EQ(run("sweep " + p.string() + " --out " + dir.string() + " --jobs 2", root_ / "killed.log"), 0)
      << read_text(root_ / "killed.log");
  EXPECT_NE(read_text(root_ / "killed.log").find(std::to_string(3 - done_before) + " run now"), std::string::npos)
      << read_text(root_ / "killed.log");
  for (const auto& [id, t] : kept) EXPECT_EQ(fs::last_write_time(dir / "points" / id / "status.json"), t) << id << " was redone";

  // Same numbers as a sweep that was never interrupted.
  const fs::path clean = root_ / "clean";
  ASSERT_EQ(run("sweep " + p.string() + " --out " + clean.string() + " --jobs 2", root_ / "clean.log"), 0);
  auto a = read_index(dir), b = read_index(clean);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].at("status"), "done");
    for (const auto& [column, value] : a[i]) {
      if (column.find("_cm") != std::string::npos) {
        EXPECT_EQ(value, b[i].at(column)) << column;
      }
    }
  }
}

TEST_F(SweepRunner, PlanErrorsStopBeforeAnythingRuns) {
  const fs::path dir = root_ / "bad_plan";
  const fs::path p = plan("bad_plan", data_list() + "seeds: [1]\ngrid:\n  restarts: [1, many]\n");
  EXPECT_EQ(run("sweep " + p.string() + " --out " + dir.string(), root_ / "bad_plan.log"), 2);
  EXPECT_NE(read_text(root_ / "bad_plan.log").find(p.string() + ":7: restarts: expected an integer, got 'many'"), std::string::npos)
      << read_text(root_ / "bad_plan.log");
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
