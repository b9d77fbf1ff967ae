// The viewer's page in headless Chromium: the 3-D scene shows the arm's colour where
// eyehand's own renderer, given the simulator's link poses and the page's camera, puts it, a slider moved by the page's own script reaches the rig's command, and
// stopping the server leaves no connection of it open. The screenshot is the README's.
#include "tests/serve/headless_browser.h"
#include "tests/serve/viewer_rig.h"
#include "tests/temp_dir.h"

#include "rig/ground_truth.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/serve/rig_driver.h"
#include "tools/serve/viewer_server.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

namespace eyehand::serve {
namespace {

using nlohmann::json;
using rig::Status;
using namespace std::chrono_literals;

constexpr int kWidth = 1280, kHeight = 900;
constexpr double kBallRadius = 0.08;
const Eigen::Vector3d kBallAt{0.35, -0.55, 0.25};
const Eigen::Vector4d kBallRgba{0.85, 0.12, 0.08, 1.0};
constexpr double kBoardSide = 0.5;
const Eigen::Vector3d kBoardAt{0.95, 0.55, 0.005};

// TCP sockets of this machine whose local port is `port`, by state (the kernel's
// /proc/net/tcp: "01" established, "08" close-wait, "0A" listening), IPv4 and IPv6.
std::map<std::string, int> sockets_on_port(int port) {
  std::map<std::string, int> states;
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.rfind(':');
      if (colon != std::string::npos && std::stoi(local.substr(colon + 1), nullptr, 16) == port) ++states[state];
    }
  }
  return states;
}

int open_sockets(int port) {
  const auto s = sockets_on_port(port);
  auto count = [&](const char* state) { return s.count(state) ? s.at(state) : 0; };
  return count("01") + count("08") + count("0A");
}

// The page's first view as a pinhole camera of eyehand's own renderer: three.js's
// PerspectiveCamera (from eye to target, world z up, vertical field of view) over a
// drawing area of width x height px, in the optical convention (z forward, x right, y
// down; pixel (0, 0) the top-left pixel's centre).
render::PinholeCamera page_camera(const ViewerView& view, int width, int height, Eigen::Isometry3d& world_T_optical) {
  render::PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * height / std::tan(0.5 * view.fov_deg * M_PI / 180.0);
  camera.cx = 0.5 * width - 0.5;
  camera.cy = 0.5 * height - 0.5;
  camera.near_m = 0.01;
  camera.far_m = 200.0;
  const Eigen::Vector3d z = (view.target - view.eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  world_T_optical.setIdentity();
  world_T_optical.linear() << x, z.cross(x), z;
  world_T_optical.translation() = view.eye;
  return camera;
}

// The arm's blue (assets/urdf/eyehand_rig.urdf, arm_blue 0.2 0.38 0.7) under white light:
// diffuse shading scales all three channels alike, so blue's share stays ~0.55; the
// backgrounds, the floor, the table and the grey parts have 0.22 to 0.38.
// The ball's red the same way: red's share ~0.8, the table's wood 0.45.
cv::Mat colour_mask(const cv::Mat& bgr, int channel, double share) {
  cv::Mat mask(bgr.size(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
      const double sum = double(p[0]) + p[1] + p[2];
      if (sum > 30 && p[channel] / sum > share) mask.at<std::uint8_t>(y, x) = 255;
    }
  }
  return mask;
}
cv::Mat arm_mask(const cv::Mat& bgr) { return colour_mask(bgr, 0, 0.45); }
cv::Mat ball_mask(const cv::Mat& bgr) { return colour_mask(bgr, 2, 0.6); }

// Pixels in both masks over pixels in either.
double overlap(const cv::Mat& a, const cv::Mat& b) {
  const double either = cv::countNonZero(a | b);
  return either > 0 ? cv::countNonZero(a & b) / either : 0.0;
}

TEST(ViewerInTheBrowser, ShowsTheRobotTakesASliderAndClosesEveryConnection) {
  eyehand::testing::TempDir dir("viewer_browser");
  const auto started = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  // Chromium starts up while the rig and the server do.
  eyehand::testing::HeadlessBrowser browser(dir.path() / "profile", kWidth, kHeight);
  LiveFeed feed;
  DriverOptions options;
  options.detector = protocols::HandEyeConfig{}.detector;
  RigDriver driver([] { return testing::viewer_rig(); }, feed, options);
  ServerOptions server_options;
  server_options.port = 0;
  // A ball beside the robot, as the scene's objects are described (the simulator has none
  // of its own yet): the page draws it where it starts.
  SceneDescription scene = driver.scene();
  ViewerObject ball;
  ball.name = "ball";
  ball.visuals.resize(1);
  ball.visuals[0].geometry.kind = model::Geometry::Kind::kSphere;
  ball.visuals[0].geometry.radius = kBallRadius;
  ball.visuals[0].material = model::Material{"ball_red", kBallRgba, false};
  ball.pose.translation() = kBallAt;
  scene.objects.push_back(ball);
  // And a textured board flat on the floor, its quadrants' colours telling its image's
  // orientation.
  Eigen::Isometry3d board_pose = Eigen::Isometry3d::Identity();
  board_pose.translation() = kBoardAt;
  scene.objects.push_back(testing::textured_board(dir.path() / "board", kBoardSide, board_pose));
  ViewerServer server(describe_scene(scene), feed, driver, server_options);
  const int port = server.port();

  browser.navigate(server.url(), 20s);
  std::printf("page loaded after %.1f s\n", seconds());
  ASSERT_EQ(browser.evaluate("eyehand.ready.then(() => eyehand.rendered > 0)", 30s), true);
  std::printf("scene drawn after %.1f s; the page's own times (ms): %s\n", seconds(),
              browser.evaluate("JSON.stringify(eyehand.timing)").get<std::string>().c_str());
  // Every camera's stream has shown a frame.
  json shown;
  for (int i = 0; i < 100; ++i) {
    shown = browser.evaluate("[...document.images].filter((i) => i.naturalWidth > 0).length");
    if (shown == 3) break;
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(shown, 3) << "camera images shown";

  // The page's own script moves a slider as a hand would, and the rig's command follows.
  const json value = browser.evaluate(R"((() => {
      const s = document.querySelector('input[data-group="arm"][data-joint="arm_joint_2"]');
      s.value = Number(s.min) + 0.42 * (Number(s.max) - Number(s.min));
      s.dispatchEvent(new Event('input'));
      s.dispatchEvent(new Event('change'));
      return Number(s.value);
    })())");
  ASSERT_TRUE(value.is_number());
  double goal = NAN;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(driver.run_on_loop([&](rig::Rig& r) {
      goal = r.arm().goal()[1];
      return Status::ok();
    }));
    if (goal == value.get<double>()) break;
    std::this_thread::sleep_for(30ms);
  }
  EXPECT_EQ(goal, value.get<double>()) << "arm_joint_2's target";
  json answered;
  for (int i = 0; i < 100 && answered.is_null(); ++i) {
    answered = browser.evaluate("eyehand.lastAnswer && eyehand.lastAnswer.status");
    if (answered.is_null()) std::this_thread::sleep_for(30ms);
  }
  EXPECT_EQ(answered, "ok") << "the page's answer to its command";

  // The arm arrives and holds still; the page has drawn a state from after that.
  std::uint64_t arrived = 0;
  for (int i = 0; i < 300 && arrived == 0; ++i) {
    ASSERT_TRUE(driver.run_on_loop([&](rig::Rig& r) {
      rig::JointGroupState state;
      if (r.arm().read(state) && std::abs(state.position[1] - goal) < 1e-3 && std::abs(state.velocity[1]) < 1e-3) arrived = r.tick();
      return Status::ok();
    }));
    if (arrived == 0) std::this_thread::sleep_for(30ms);
  }
  ASSERT_GT(arrived, 0u) << "arm_joint_2 never reached its target";
  for (int i = 0; i < 200 && browser.evaluate("eyehand.state.tick").get<std::uint64_t>() < arrived + 2; ++i) {
    std::this_thread::sleep_for(20ms);
  }
  browser.evaluate("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => done(true))))");

  const json rect = browser.evaluate("eyehand.sceneRect()");
  const cv::Mat shot = browser.screenshot();
  std::printf("screenshot after %.1f s\n", seconds());
  ASSERT_EQ(shot.size(), cv::Size(kWidth, kHeight));
  cv::imwrite(std::string(EYEHAND_SCREENSHOT_DIR) + "/serve_viewer.png", shot, {cv::IMWRITE_PNG_COMPRESSION, 9});
  const cv::Rect area(rect["x"].get<int>(), rect["y"].get<int>(), rect["width"].get<int>(), rect["height"].get<int>());
  ASSERT_EQ(area & cv::Rect(0, 0, kWidth, kHeight), area);

  // The arm where eyehand's own renderer draws it from the simulator's link poses and the
  // page's camera: on the rig's loop between ticks, as the simulator's GL context is that
  // thread's.
  Eigen::Isometry3d world_T_optical;
  const render::PinholeCamera camera = page_camera(driver.scene().view, area.width, area.height, world_T_optical);
  cv::Mat expected;
  ASSERT_TRUE(driver.run_on_loop([&](rig::Rig& r) {
    const model::RobotModel& robot = *r.model();
    std::vector<Eigen::Isometry3d> links;
    for (const model::Link& link : robot.links) {
      Eigen::Isometry3d pose;
      if (!r.ground_truth()->link_pose(link.name, pose)) return Status{rig::StatusCode::kInvalidArgument, link.name};
      links.push_back(pose);
    }
    render::RenderOptions plain;
    plain.ground = false;
    plain.background_rgb = {0.93, 0.93, 0.93};
    render::Renderer renderer(robot, plain);
    renderer.set_marker("ball", kBallAt, kBallRadius, kBallRgba, false);
    expected = renderer.render_color(camera, world_T_optical, links).clone();
    return Status::ok();
  }, 60s));
  // The board is the page's only (the renderer draws the robot and the ball): its
  // quadrants' blue and red are left out of both images' masks.
  cv::Mat beside_board(area.size(), CV_8UC1, cv::Scalar(255));
  {
    std::vector<cv::Point> corners;
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)}) {
      const auto uv = render::project(camera, world_T_optical, kBoardAt + Eigen::Vector3d(c.x(), c.y(), 0) * 0.5 * kBoardSide);
      ASSERT_TRUE(uv);
      corners.emplace_back(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
    }
    cv::fillConvexPoly(beside_board, corners, cv::Scalar(0));
    cv::erode(beside_board, beside_board, cv::Mat(), cv::Point(-1, -1), 4);  // and its edges' blend
  }
  const cv::Mat drawn = arm_mask(shot(area)) & beside_board, projected = arm_mask(expected) & beside_board;
  const cv::Mat ball_drawn = ball_mask(shot(area)) & beside_board, ball_projected = ball_mask(expected) & beside_board;
  std::printf("arm pixels: %d in the page, %d by the renderer, overlap %.2f; ball: %d, %d, overlap %.2f\n",
              cv::countNonZero(drawn), cv::countNonZero(projected), overlap(drawn, projected),
              cv::countNonZero(ball_drawn), cv::countNonZero(ball_projected), overlap(ball_drawn, ball_projected));
  EXPECT_GT(cv::countNonZero(projected), 1000) << "the arm should cover some of the view";
  EXPECT_GT(overlap(drawn, projected), 0.7) << "the page's arm is not where the renderer draws it";
  EXPECT_GT(cv::countNonZero(ball_projected), 300) << "the ball should be in the view";
  EXPECT_GT(overlap(ball_drawn, ball_projected), 0.7) << "the page's ball is not where the renderer draws it";
  if (HasFailure()) cv::imwrite(std::string(EYEHAND_SCREENSHOT_DIR) + "/serve_viewer_expected.png", expected);

  // The board's quadrants where the pinhole projection of their centres puts them, each in
  // its image's colour: the texture is drawn, and the right way round.
  {
    const std::pair<Eigen::Vector2d, const char*> quadrants[] = {
        {{-1, +1}, "red"}, {{+1, +1}, "green"}, {{-1, -1}, "blue"}, {{+1, -1}, "white"}};
    for (const auto& [corner, colour] : quadrants) {
      const Eigen::Vector3d at = kBoardAt + Eigen::Vector3d(corner.x(), corner.y(), 0) * 0.25 * kBoardSide;
      const auto uv = render::project(camera, world_T_optical, at);
      ASSERT_TRUE(uv) << colour << " quadrant behind the camera";
      const cv::Point p(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
      ASSERT_TRUE(cv::Rect(1, 1, area.width - 2, area.height - 2).contains(p)) << colour << " quadrant out of view";
      const cv::Scalar mean = cv::mean(shot(area)(cv::Rect(p.x - 1, p.y - 1, 3, 3)));
      const double b = mean[0], g = mean[1], r = mean[2], sum = b + g + r;
      const std::string seen = sum < 60 ? "dark" : r / sum > 0.6 ? "red" : g / sum > 0.6 ? "green" : b / sum > 0.6 ? "blue"
                             : std::min({r, g, b}) / std::max({r, g, b}) > 0.8 && sum > 400 ? "white" : "other";
      EXPECT_EQ(seen, colour) << "at (" << p.x << ", " << p.y << ") BGR " << b << " " << g << " " << r;
    }
  }

  // The page holds the state stream and three camera streams; stopping the server closes
  // them and every other connection of its port.
  EXPECT_GE(open_sockets(port), 5) << "the listening socket and four streams";
  server.stop();
  EXPECT_EQ(open_sockets(port), 0);
  EXPECT_EQ(server.open_streams(), 0);
  for (int i = 0; i < 100 && browser.evaluate("eyehand.source.readyState") == 1; ++i) std::this_thread::sleep_for(30ms);
  EXPECT_NE(browser.evaluate("eyehand.source.readyState"), 1) << "the page's state stream is still open";
  driver.stop();
  std::printf("done after %.1f s\n", seconds());
}

}  // namespace
}  // namespace eyehand::serve
