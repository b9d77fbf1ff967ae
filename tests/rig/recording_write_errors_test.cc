// A recording write that fails (a full disk, a lost device) is an error at the row that
// failed, naming the file, not a surprise at finish() hours later; the rows before it stay.
// The disk is "full" through RLIMIT_FSIZE: a write past the limit fails with EFBIG.
#include "rig/recording.h"
#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

namespace eyehand::rig {
namespace {

RecordingLayout one_joint_layout() {
  RecordingLayout layout;
  layout.rig_name = "write-errors";
  JointGroupSpec spec;
  JointSpec j;
  j.name = "shoulder";
  j.lower = -1;
  j.upper = 1;
  spec.joints = {j};
  layout.groups.emplace_back("arm", spec);
  return layout;
}

Observation row(std::uint64_t tick) {
  Observation obs;
  obs.tick = tick;
  GroupObservation g;
  g.name = "arm";
  g.state.stamp.time_ns = static_cast<std::int64_t>(tick) * 40'000'000;
  g.state.stamp.sequence = tick;
  g.state.position = {0.1 * static_cast<double>(tick)};
  g.state.velocity = {1.0 / 3.0};
  g.state.effort = {-2.5e-7};
  obs.joints.push_back(g);
  return obs;
}

// Lowers the file size limit for the test's duration; SIGXFSZ ignored so that the write
// fails with EFBIG instead of killing the process.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = saved_;
    lowered.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lowered);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(RecordingWriteErrors, AFullDiskStopsTheRecordingAtTheRowThatFailed) {
  eyehand::testing::TempDir tmp("rec_full");
  const auto dir = tmp.path() / "rec";
  Recorder recorder(dir, one_joint_layout(), "name: write-errors\n");
  const auto partial = dir / ".joints_arm.csv.partial";
  constexpr rlim_t kLimit = 4096;
  // Every row holds more than 40 characters (seven stamp cells and three numbers), so
  // the limit is passed within kLimit / 40 rows; a recorder that never looks at its
  // streams records all of them without a word.
  const std::uint64_t bound = kLimit / 40 + 1;
  std::uint64_t failed_at = 0;
  std::string message;
  {
    FileSizeLimit limit(kLimit);
    for (std::uint64_t t = 1; t <= bound && failed_at == 0; ++t) {
      try {
        recorder.record(row(t));
      } catch (const std::runtime_error& e) {
        failed_at = t;
        message = e.what();
      }
    }
  }
  ASSERT_NE(failed_at, 0u) << bound << " rows of over 40 bytes into a " << kLimit << "-byte limit, and no error";
  EXPECT_NE(message.find(partial.string()), std::string::npos) << "names the file: " << message;
  // Everything up to the limit is kept: the complete rows before the failing one are there.
  EXPECT_EQ(std::filesystem::file_size(partial), kLimit);
  std::ifstream in(partial);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("index,tick,", 0), 0u) << line;
  std::uint64_t whole_rows = 0;
  while (std::getline(in, line) && !in.eof()) ++whole_rows;
  EXPECT_GE(whole_rows, failed_at - 1) << "the rows before the failing one are kept";
}

}  // namespace
}  // namespace eyehand::rig
