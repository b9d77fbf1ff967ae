// The opencv cameras' streams in time: each stream read on a thread of its own under one
// deadline, frames stamped, each pair's left-right gap measured, device controls checked,
// and the mono camera. Sources are real ones OpenCV reads: image sequences, and MJPEG
// written into named pipes that FFmpeg reads as it would a camera's stream, with the
// writer's clock as the independent account of when each frame went out.
#include "tests/rig/rig_test_support.h"

#include "rig/backends/camera/frame_timing.h"
#include "rig/backends/common/duration_quantiles.h"
#include "rig/rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace eyehand::rig::testing {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr int kEyeW = 160, kEyeH = 120;

std::int64_t steady_ns() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

// Frame `i`: a gradient with a disc that moves with i, so that frames are told apart.
cv::Mat numbered_frame(int i, int width = kEyeW) {
  cv::Mat img(kEyeH, width, CV_8UC3);
  for (int y = 0; y < kEyeH; ++y) img.row(y).setTo(cv::Scalar(40 + y, 70, 90));
  cv::circle(img, {20 + 25 * i, 60}, 12, cv::Scalar(30, 30, 230), cv::FILLED);
  return img;
}

RigConfig camera_rig(const fs::path& dir, const std::string& components) {
  const fs::path file = dir / "streams.yaml";
  std::ofstream(file) << "name: streams\ntick: 0.04\ncomponents:\n" << components;
  return load_rig_config(file);
}

const char* kFfmpegOptions = "input_format;mjpeg|probesize;32|analyzeduration;0";

// MJPEG frames written into a named pipe by a thread of its own, as a UVC camera's
// stream arrives: each frame's first header bytes go out right after the frame before
// (all frames of one size and quality share them), so FFmpeg's parser ends a frame as
// soon as it is written instead of when the next one starts.
class MjpegPipe {
 public:
  explicit MjpegPipe(fs::path path) : path_(std::move(path)) {
    std::signal(SIGPIPE, SIG_IGN);  // a reader that closed its end is a failed write, not a killed test
    EXPECT_EQ(::mkfifo(path_.c_str(), 0600), 0) << path_;
    thread_ = std::thread([this] { serve(); });
  }
  ~MjpegPipe() { close(); }

  // Writes `image` after `delay_s` (on the writer's thread; returns at once).
  void send(const cv::Mat& image, double delay_s = 0) {
    std::lock_guard lock(mutex_);
    queue_.push_back({image.clone(), delay_s});
    changed_.notify_all();
  }
  // Waits until everything sent is written; returns when each of them went out (ns).
  std::vector<std::int64_t> wait_written() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() && !writing_; });
    return written_ns_;
  }
  // The reader sees the end of the stream.
  void close() {
    {
      std::lock_guard lock(mutex_);
      if (quit_) return;
      quit_ = true;
      changed_.notify_all();
    }
    // A writer still waiting for a reader to open the pipe is let through by one.
    const int unblock = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK);
    thread_.join();
    if (unblock >= 0) ::close(unblock);
  }

 private:
  struct Item {
    cv::Mat image;
    double delay_s;
  };
  void serve() {
    const int fd = ::open(path_.c_str(), O_WRONLY);  // blocks until FFmpeg opens the pipe
    std::vector<std::uint8_t> bytes, ahead;
    for (;;) {
      Item item;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return quit_ || !queue_.empty(); });
        if (queue_.empty()) break;  // quit, all written
        item = std::move(queue_.front());
        queue_.pop_front();
        writing_ = true;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(item.delay_s));
      cv::imencode(".jpg", item.image, bytes, {cv::IMWRITE_JPEG_QUALITY, 95});
      EXPECT_TRUE(ahead.empty() || std::equal(ahead.begin(), ahead.end(), bytes.begin()));
      const bool ok = write_all(fd, bytes.data() + ahead.size(), bytes.size() - ahead.size());
      ahead.assign(bytes.begin(), bytes.begin() + 64);
      const bool ahead_ok = ok && write_all(fd, ahead.data(), ahead.size());
      std::lock_guard lock(mutex_);
      if (ahead_ok) written_ns_.push_back(steady_ns());
      writing_ = false;
      changed_.notify_all();
    }
    if (fd >= 0) ::close(fd);
  }
  static bool write_all(int fd, const std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd, p, n);
      if (w <= 0) return false;
      p += w, n -= static_cast<std::size_t>(w);
    }
    return true;
  }

  fs::path path_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  std::vector<std::int64_t> written_ns_;
  bool writing_ = false, quit_ = false;
  std::thread thread_;
};

double mean_difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / a.total() / 3; }

nlohmann::json camera_timing(const Rig& rig, const std::string& camera) {
  return nlohmann::json::parse(rig.backend_info_json())["opencv"]["cameras"][camera];
}

TEST(OpenCvCameraStreams, ImageSequenceFramesAreStampedWhenGrabbedAndEveryPairsGapIsMeasured) {
  TempDir tmp("streams_sequences");
  fs::create_directories(tmp.path() / "l");
  fs::create_directories(tmp.path() / "r");
  constexpr int kN = 4;
  for (int i = 0; i < kN; ++i) {
    ASSERT_TRUE(cv::imwrite((tmp.path() / "l" / (std::to_string(i) + ".png")).string(), numbered_frame(i)));
    ASSERT_TRUE(cv::imwrite((tmp.path() / "r" / (std::to_string(i) + ".png")).string(), numbered_frame(i + 1)));
  }
  Rig rig(camera_rig(tmp.path(), "  stereo: {backend: opencv, api: images, left: l/%d.png, right: r/%d.png, width: 160, "
                                 "height: 120, fx: 150, baseline: 0.06, max_pair_gap: 1}\n"));
  rig.activate();
  std::int64_t longest_step = 0;
  for (int i = 0; i < kN; ++i) {
    const std::int64_t before = steady_ns();
    ASSERT_TRUE(rig.step());
    const std::int64_t after = steady_ns();
    longest_step = std::max(longest_step, after - before);
    Observation obs;
    ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
    EXPECT_EQ(mean_difference(obs.frame.right, numbered_frame(i + 1)), 0) << "frame " << i;
    // Grabbed within the step, on the steady clock this test reads.
    EXPECT_GE(obs.frame.stamp.time_ns, before);
    EXPECT_LE(obs.frame.stamp.time_ns, after);
  }
  const nlohmann::json t = camera_timing(rig, "stereo");
  EXPECT_EQ(t["images"], 2 * kN) << t;
  EXPECT_EQ(t["stamped_by"]["grab"], 2 * kN) << t;
  EXPECT_EQ(t["pairs"], kN) << t;
  EXPECT_EQ(t["bad_pairs"], 0) << t;
  EXPECT_GE(t["pair_gap_ms"]["max"].get<double>(), 0.0);
  EXPECT_LE(t["pair_gap_ms"]["max"].get<double>(), longest_step * 1e-6 * 1.01) << t;
  rig.cleanup();
}

TEST(OpenCvCameraStreams, AStalledStreamGivesNoDataWithinItsReadTimeoutAndThenItsNextFrame) {
  TempDir tmp("streams_stall");
  MjpegPipe pipe(tmp.path() / "pair.mjpeg");
  pipe.send(numbered_frame(0, 2 * kEyeW));  // what the open probes
  Rig rig(camera_rig(tmp.path(), std::string("  stereo: {backend: opencv, api: ffmpeg, source: pair.mjpeg, ffmpeg_options: \"") +
                                     kFfmpegOptions + "\", width: 160, height: 120, fx: 150, baseline: 0.06, read_timeout: 0.3}\n"));
  rig.activate();
  Observation obs;
  ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
  pipe.send(numbered_frame(1, 2 * kEyeW));
  pipe.wait_written();
  ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.observe(obs)) << obs.frame_status;
  EXPECT_LT(mean_difference(obs.frame.left, numbered_frame(1, 2 * kEyeW)(cv::Rect(0, 0, kEyeW, kEyeH))), 3.0);
  // Nothing more comes, and the pipe stays open: a camera that stalled.
  const auto before = std::chrono::steady_clock::now();
  ASSERT_TRUE(rig.step());
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  EXPECT_GE(waited, 0.25);
  EXPECT_LT(waited, 0.3 + 0.7) << "the step waited past the read timeout";
  StereoFrame frame;
  const Status stalled = rig.stereo().read(frame);
  EXPECT_EQ(stalled.code(), StatusCode::kNoData) << stalled;
  EXPECT_THAT(stalled.message(), AllOf(HasSubstr("pair.mjpeg"), HasSubstr("read_timeout")));
  // The camera comes back: its next frame is delivered, not the one before the stall.
  pipe.send(numbered_frame(2, 2 * kEyeW));
  pipe.wait_written();
  bool back = false;
  for (int tick = 0; tick < 3 && !back; ++tick) {
    ASSERT_TRUE(rig.step());
    back = rig.stereo().read(frame).is_ok();
  }
  ASSERT_TRUE(back);
  EXPECT_LT(mean_difference(frame.left, numbered_frame(2, 2 * kEyeW)(cv::Rect(0, 0, kEyeW, kEyeH))), 3.0);
  // Unplugged: the end of the stream, again no data.
  pipe.close();
  ASSERT_TRUE(rig.step());
  EXPECT_EQ(rig.stereo().read(frame).code(), StatusCode::kNoData);
  rig.cleanup();
}

TEST(OpenCvCameraStreams, APairWhoseFramesAreFurtherApartThanMaxPairGapIsNoPair) {
  TempDir tmp("streams_gap");
  MjpegPipe left(tmp.path() / "left.mjpeg"), right(tmp.path() / "right.mjpeg");
  left.send(numbered_frame(0));
  right.send(numbered_frame(0));
  Rig rig(camera_rig(tmp.path(), std::string("  stereo: {backend: opencv, api: ffmpeg, left: left.mjpeg, right: right.mjpeg, "
                                             "ffmpeg_options: \"") +
                                     kFfmpegOptions + "\", width: 160, height: 120, fx: 150, baseline: 0.06, "
                                                      "max_pair_gap: 0.1, read_timeout: 1}\n"));
  rig.activate();
  StereoFrame frame;
  ASSERT_TRUE(rig.step());
  ASSERT_TRUE(rig.stereo().read(frame));  // the first frames, both waiting
  // The right camera's frame comes 300 ms after the left's.
  left.send(numbered_frame(1));
  right.send(numbered_frame(1), 0.3);
  ASSERT_TRUE(rig.step());
  const Status late = rig.stereo().read(frame);
  EXPECT_EQ(late.code(), StatusCode::kNoData) << late;
  EXPECT_THAT(late.message(), AllOf(HasSubstr("max_pair_gap"), HasSubstr("100.00 ms")));
  const std::int64_t left_sent = left.wait_written().back(), right_sent = right.wait_written().back();
  EXPECT_GE(right_sent - left_sent, 200'000'000);  // the left's encoding starts as the right's wait does
  // Both together again: a pair, stamped between its two frames' grabs.
  left.send(numbered_frame(2));
  right.send(numbered_frame(2));
  left.wait_written();
  right.wait_written();
  const std::int64_t before = steady_ns();
  ASSERT_TRUE(rig.step());
  const Status together = rig.stereo().read(frame);
  ASSERT_TRUE(together) << together;
  EXPECT_LT(mean_difference(frame.right, numbered_frame(2)), 3.0);
  EXPECT_GE(frame.stamp.time_ns, before);
  const nlohmann::json t = camera_timing(rig, "stereo");
  EXPECT_EQ(t["pairs"], 3) << t;
  EXPECT_EQ(t["bad_pairs"], 1) << t;
  // The late pair's gap is the writer's delay as this side measured it, less what
  // decoding and scheduling shift (tens of ms on an instrumented build).
  EXPECT_GT(t["pair_gap_ms"]["max"].get<double>(), (right_sent - left_sent) * 1e-6 - 100) << t;
  EXPECT_LT(t["pair_gap_ms"]["max"].get<double>(), (right_sent - left_sent) * 1e-6 + 100) << t;
  rig.cleanup();
}

TEST(OpenCvCameraStreams, DeviceControlsASourceCannotTakeAreErrorsNamingTheKey) {
  TempDir tmp("streams_controls");
  fs::create_directories(tmp.path() / "l");
  ASSERT_TRUE(cv::imwrite((tmp.path() / "l" / "0.png").string(), numbered_frame(0)));
  const std::string mono = "  wrist: {backend: opencv, kind: camera, api: images, source: l/%d.png, width: 160, height: 120, "
                           "fx: 150, ";
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"fps: 25}", {"fps", "l/%d.png", "refused", "CV_IMAGES"}},
      {"gain: 4}", {"gain", "refused"}},
      {"buffer_size: 2}", {"buffer_size", "refused"}},
      {"fourcc: MJPG}", {"fourcc", "refused"}},
      {"exposure: 0.01}", {"exposure", "V4L2"}},
      {"exposure: auto}", {"exposure", "V4L2"}},
      {"exposure: 0}", {"exposure"}},
      {"fourcc: MJP}", {"fourcc", "four characters"}},
      {"buffer_size: 0}", {"buffer_size"}},
  };
  for (const auto& [controls, said] : cases) {
    try {
      Rig rig(camera_rig(tmp.path(), mono + controls + "\n"));
      rig.configure();
      ADD_FAILURE() << "accepted: " << controls;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("streams.yaml")) << controls;
      for (const std::string& s : said) EXPECT_THAT(e.what(), HasSubstr(s)) << controls;
    }
  }
}

// A ROS camera_info with radial distortion k1: a dot drawn in the raw image where the
// model below puts an undistorted pixel must come out of the camera at that pixel.
TEST(OpenCvMonoCamera, ReadsItsStreamUndistortedByItsCalibrationAndStampsEachFrame) {
  TempDir tmp("mono_opencv");
  const double fx = 170, fy = 165, cx = 81, cy = 58.5, k1 = -0.25;      // raw
  const double pf = 150, pcx = 79.5, pcy = 59.5;                        // undistorted pinhole
  std::ofstream(tmp.path() / "wrist.yaml")
      << "image_width: 160\nimage_height: 120\ncamera_name: wrist\n"
      << "camera_matrix: {rows: 3, cols: 3, data: [" << fx << ", 0, " << cx << ", 0, " << fy << ", " << cy << ", 0, 0, 1]}\n"
      << "distortion_model: plumb_bob\ndistortion_coefficients: {rows: 1, cols: 5, data: [" << k1 << ", 0, 0, 0, 0]}\n"
      << "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
      << "projection_matrix: {rows: 3, cols: 4, data: [" << pf << ", 0, " << pcx << ", 0, 0, " << pf << ", " << pcy
      << ", 0, 0, 0, 1, 0]}\n";
  const cv::Point2d targets[] = {{25, 20}, {135, 100}, {80, 60}};
  fs::create_directories(tmp.path() / "raw");
  for (int i = 0; i < 3; ++i) {
    const double x = (targets[i].x - pcx) / pf, y = (targets[i].y - pcy) / pf, s = 1 + k1 * (x * x + y * y);
    cv::Mat raw(kEyeH, kEyeW, CV_8UC3, cv::Scalar(30, 30, 30));
    cv::circle(raw, cv::Point(static_cast<int>(std::lround((fx * x * s + cx) * 16)), static_cast<int>(std::lround((fy * y * s + cy) * 16))),
               3 * 16, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, 4);
    ASSERT_TRUE(cv::imwrite((tmp.path() / "raw" / (std::to_string(i) + ".png")).string(), raw));
  }
  Rig rig(camera_rig(tmp.path(), "  wrist: {backend: opencv, kind: camera, api: images, source: raw/%d.png, calibration: wrist.yaml}\n"));
  rig.activate();
  ASSERT_EQ(rig.camera_names(), std::vector<std::string>{"wrist"});
  const CameraSpec spec = rig.camera("wrist").spec();
  EXPECT_EQ(spec.fx, pf);
  EXPECT_EQ(spec.cx, pcx);
  EXPECT_EQ(spec.width, kEyeW);
  for (int i = 0; i < 3; ++i) {
    const std::int64_t before = steady_ns();
    ASSERT_TRUE(rig.step());
    const std::int64_t after = steady_ns();
    CameraFrame frame;
    ASSERT_TRUE(rig.camera("wrist").read(frame));
    EXPECT_EQ(frame.stamp.sequence, static_cast<std::uint64_t>(i + 1));
    EXPECT_GE(frame.stamp.time_ns, before);
    EXPECT_LE(frame.stamp.time_ns, after);
    cv::Mat grey, mask;
    cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, mask, 128, 255, cv::THRESH_BINARY);
    const cv::Moments m = cv::moments(mask, true);
    ASSERT_GT(m.m00, 0);
    EXPECT_NEAR(m.m10 / m.m00, targets[i].x, 0.3) << "dot " << i;
    EXPECT_NEAR(m.m01 / m.m00, targets[i].y, 0.3) << "dot " << i;
    EXPECT_EQ(rig.camera("wrist").read(frame).code(), StatusCode::kStale);
  }
  ASSERT_TRUE(rig.step());
  CameraFrame frame;
  EXPECT_EQ(rig.camera("wrist").read(frame).code(), StatusCode::kNoData);  // the sequence ended
  EXPECT_EQ(camera_timing(rig, "wrist")["images"], 3);
  rig.cleanup();
}

TEST(FrameTiming, ADriverTimeOnTheSteadyClockIsTheStampAnyOtherFallsBackToTheGrab) {
  const std::int64_t grab = 50'000'000'000;  // 50 s of uptime
  // Captured 12 ms before the grab, the frame waited in the driver's queue.
  camera::EyeStamp s = camera::eye_stamp(grab, grab - 12'000'000);
  EXPECT_EQ(s.ns, grab - 12'000'000);
  EXPECT_EQ(s.source, camera::StampSource::kDriver);
  EXPECT_EQ(s.grab_lag_ns, 12'000'000);
  // Read a hair after the grab's clock reading: the same instant.
  s = camera::eye_stamp(grab, grab + 300'000);
  EXPECT_EQ(s.ns, grab);
  EXPECT_EQ(s.source, camera::StampSource::kDriver);
  // A wall-clock time (2026 since 1970) or a frame seconds old: not this clock.
  for (const std::int64_t other : {std::int64_t{1'798'000'000'000'000'000}, grab - 3'000'000'000, grab + 5'000'000}) {
    s = camera::eye_stamp(grab, other);
    EXPECT_EQ(s.ns, grab) << other;
    EXPECT_EQ(s.source, camera::StampSource::kGrab) << other;
    EXPECT_TRUE(s.driver_rejected) << other;
  }
  s = camera::eye_stamp(grab, std::nullopt);
  EXPECT_EQ(s.source, camera::StampSource::kGrab);
  EXPECT_FALSE(s.driver_rejected);
}

// Against the exact order statistic of the same values (std::nth_element), on samples
// of a few shapes: every quantile within the histogram's 1 % bins.
TEST(DurationQuantiles, AgreeWithTheExactOrderStatisticWithinOnePercentInFixedMemory) {
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> ticks(std::log(5e-3), 0.4);  // step times around 5 ms
  std::exponential_distribution<double> gaps(1 / 2e-3);
  std::uniform_real_distribution<double> wide(0, 2.0);
  for (int shape = 0; shape < 3; ++shape) {
    device::DurationQuantiles q;
    const std::size_t size_before = sizeof q;
    std::vector<double> all;
    for (int i = 0; i < 50'000; ++i) {
      const double v = shape == 0 ? ticks(rng) : shape == 1 ? gaps(rng) : wide(rng);
      q.add(v);
      all.push_back(v);
    }
    EXPECT_EQ(sizeof q, size_before);
    EXPECT_EQ(q.count(), all.size());
    for (const double p : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
      std::vector<double> v = all;
      const auto k = static_cast<std::size_t>(std::llround(p * static_cast<double>(v.size() - 1)));
      std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
      const double exact = v[k];
      EXPECT_NEAR(q.quantile(p), exact, std::max(0.01 * exact, 1e-6)) << "shape " << shape << " q " << p;
    }
    EXPECT_EQ(q.max(), *std::max_element(all.begin(), all.end()));
    EXPECT_EQ(q.min(), *std::min_element(all.begin(), all.end()));
  }
  device::DurationQuantiles empty;
  EXPECT_EQ(empty.quantile(0.5), 0);
  device::DurationQuantiles one;
  one.add(0.0123);
  EXPECT_EQ(one.quantile(0.5), 0.0123);  // one value: its bin's centre, kept to [min, max]
  one.add(-1);                           // a negative duration counts as 0
  EXPECT_EQ(one.min(), 0);
  one.add(std::numeric_limits<double>::infinity());  // the top bin, not a cast of infinity
  one.add(std::numeric_limits<double>::quiet_NaN()); // not counted
  EXPECT_EQ(one.count(), 3u);
  EXPECT_NEAR(one.quantile(0.5), 0.0123, 0.01 * 0.0123);  // the middle of three: its bin
}

}  // namespace
}  // namespace eyehand::rig::testing
