// The twin's camera stream, read by the opencv camera backend through FFmpeg as the twin's
// rig file has it: a real named pipe, real encoders and demuxers. Each frame must arrive
// with the stamp it was published with, a lossless stream byte for byte, and a reader
// that comes later starts its own count.
#include "tools/twin/frame_stream.h"

#include "rig/rig.h"
#include "rig/rig_config.h"
#include "tests/temp_dir.h"
#include "vision/led_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <random>
#include <thread>

namespace eyehand::twin {
namespace {
namespace fs = std::filesystem;
using eyehand::testing::TempDir;

constexpr int kWidth = 160, kHeight = 120;  // one eye

std::string camera_rig_yaml(const FrameStreamServer& server, const fs::path& stamps) {
  return "name: stream\ntick: 0.04\ncomponents:\n  stereo:\n    backend: opencv\n    source: " + server.url() +
         "\n    api: ffmpeg\n    ffmpeg_options: \"" + server.ffmpeg_options() + "\"\n    stamps: " + stamps.string() +
         "\n    width: " + std::to_string(kWidth) + "\n    height: " + std::to_string(kHeight) +
         "\n    fx: 150\n    baseline: 0.1\n    open_timeout: 5\n    read_timeout: 1\n";
}

// Publishes frames of seeded noise at 25 Hz until stopped, remembering each by its stamp.
class Publisher {
 public:
  explicit Publisher(FrameStreamServer& server) : server_(server), thread_([this] { loop(); }) {}
  ~Publisher() {
    stop_ = true;
    thread_.join();
  }
  cv::Mat frame_at(std::int64_t stamp) {
    std::lock_guard lock(mutex_);
    const auto it = frames_.find(stamp);
    return it == frames_.end() ? cv::Mat() : it->second;
  }

 private:
  void loop() {
    std::mt19937 rng(7);
    while (!stop_) {
      // Smooth content with random discs: JPEG keeps it within a few levels, while
      // any two frames differ by far more.
      cv::Mat img(kHeight, 2 * kWidth, CV_8UC3, cv::Scalar(60, 90, 120));
      std::uniform_int_distribution<int> x(0, 2 * kWidth - 1), y(0, kHeight - 1), level(0, 255);
      for (int k = 0; k < 12; ++k)
        cv::circle(img, {x(rng), y(rng)}, 14, cv::Scalar(level(rng), level(rng), level(rng)), -1, cv::LINE_AA);
      const std::int64_t stamp = std::chrono::steady_clock::now().time_since_epoch().count();
      {
        std::lock_guard lock(mutex_);
        frames_[stamp] = img;
      }
      server_.publish(img, stamp);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  }
  FrameStreamServer& server_;
  std::mutex mutex_;
  std::map<std::int64_t, cv::Mat> frames_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Reads `n` frames through a rig; each must be a published frame, found by its stamp.
void expect_frames_match(const std::string& yaml, Publisher& pub, int n, double max_mean_abs_error) {
  rig::Rig r(rig::parse_rig_config(yaml, "stream.yaml", "."));
  r.activate();
  std::int64_t last = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(r.step());
    rig::Observation obs;
    const rig::Status st = r.observe(obs);
    ASSERT_TRUE(st) << "frame " << i << ": " << st.message();
    ASSERT_TRUE(obs.has_frame) << obs.frame_status.message();
    const std::int64_t stamp = obs.frame.stamp.time_ns;
    EXPECT_GT(stamp, last) << "frame " << i << ": stamps go forward";
    last = stamp;
    const cv::Mat sent = pub.frame_at(stamp);
    ASSERT_FALSE(sent.empty()) << "frame " << i << ": stamp " << stamp << " was never published";
    cv::Mat got;
    cv::hconcat(obs.frame.left, obs.frame.right, got);
    const double err = cv::norm(got, sent, cv::NORM_L1) / static_cast<double>(got.total() * 3);
    EXPECT_LE(err, max_mean_abs_error) << "frame " << i << " is not the frame published with its stamp";
  }
  r.deactivate();
  r.cleanup();
}

TEST(FrameStream, BmpArrivesByteExactWithItsStampAndASecondReaderCountsAgain) {
  TempDir tmp("stream");
  const fs::path pipe = tmp.path() / "stereo.sock", stamps = tmp.path() / "stereo.stamps";
  FrameStreamServer server(pipe, stamps, {StreamFormat::kBmp, 95});
  Publisher pub(server);
  const std::string yaml = camera_rig_yaml(server, stamps);
  expect_frames_match(yaml, pub, 15, 0.0);
  expect_frames_match(yaml, pub, 10, 0.0);  // the stream restarts for a new reader
  EXPECT_EQ(server.stats().connections, 2u);
  EXPECT_EQ(server.error(), "");
}

TEST(FrameStream, MjpegFramesArriveWithTheirStamps) {
  TempDir tmp("stream");
  const fs::path pipe = tmp.path() / "stereo.sock", stamps = tmp.path() / "stereo.stamps";
  FrameStreamServer server(pipe, stamps, {StreamFormat::kMjpeg, 95});
  Publisher pub(server);
  // JPEG at quality 95 with 4:2:0 chroma: about 2 levels off on average; two different
  // frames of this content are tens of levels apart.
  expect_frames_match(camera_rig_yaml(server, stamps), pub, 15, 5.0);
}

TEST(FrameStream, ACameraThatStopsIsNoDataWithinTheReadTimeout) {
  TempDir tmp("stream");
  const fs::path pipe = tmp.path() / "stereo.sock", stamps = tmp.path() / "stereo.stamps";
  auto server = std::make_unique<FrameStreamServer>(pipe, stamps, FrameStreamOptions{});
  const std::string yaml = camera_rig_yaml(*server, stamps);
  auto pub = std::make_unique<Publisher>(*server);
  rig::Rig r(rig::parse_rig_config(yaml, "stream.yaml", "."));
  r.activate();
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(r.step());
    rig::Observation obs;
    ASSERT_TRUE(r.observe(obs));
  }
  pub.reset();  // the camera stops sending, then goes away
  const auto t0 = std::chrono::steady_clock::now();
  rig::Status last = rig::Status::ok();
  for (int i = 0; i < 5 && last; ++i) {
    (void)r.step();
    rig::Observation obs;
    last = r.observe(obs);
    if (last && !obs.has_frame) last = obs.frame_status;
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(last) << "a stopped camera gave frames";
  EXPECT_NE(last.message().find("stereo"), std::string::npos) << last.message();
  EXPECT_LT(waited, 10.0) << "the read did not give up";
  server.reset();
  EXPECT_FALSE(fs::exists(pipe)) << "the socket is removed with the server";
}

}  // namespace
}  // namespace eyehand::twin
