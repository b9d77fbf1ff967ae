// eyehand view: renders, for a person to look at, what the simulated rig does: a
// third-person view of the whole rig with the cameras' frusta and the LEDs, above the
// cameras' images (both eyes of the stereo pair, every mono camera), one PNG per written
// frame and the same frames as an H.264 MP4 (OpenCV's FFmpeg backend: libavcodec, which
// OpenCV's video module already links, so no ffmpeg program and no shell; the video module
// is loaded with the OpenCV camera module, rig/backends/camera/camera_module.h).
//
// The rig is opened as every command opens it (rig/load.h: a rig file, a bare URDF or a
// recording of a simulated run is not enough: the viewer needs the simulator's ground
// truth). The arm follows the scripted motion of `eyehand dump` (on eyehand's own rig a
// sweep with the hand over the table); a head, when the rig has one, fixates the hand
// LED by the simulator's ground truth (not by the vision pipeline), as the overlay says.
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/eyehand/stop_on_signal.h"

#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/backends/camera/camera_module.h"
#include "rig/backends/sim/scene_view.h"
#include "rig/load.h"
#include "rig/seed.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "tools/protocols/child_process.h"
#include "tools/protocols/dump.h"
#include "model/home_posture.h"
#include "model/core/number_text.h"
#include "model/robot_model.h"

#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using eyehand::render::PinholeCamera;

struct ViewArgs {
  std::string rig;
  std::string out;
  int frames = 100;
  int every = 1;
  bool force = false;
};

// A 3-D segment drawn into an image of `camera`, clipped at its near plane.
void draw_segment(cv::Mat& image, const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical,
                  Eigen::Vector3d a, Eigen::Vector3d b, const cv::Scalar& bgr, int thickness) {
  const Eigen::Isometry3d optical_T_world = world_T_optical.inverse();
  a = optical_T_world * a;
  b = optical_T_world * b;
  const double near = camera.near_m;
  if (a.z() < near && b.z() < near) return;
  if (a.z() < near) a = b + (a - b) * ((b.z() - near) / (b.z() - a.z()));
  if (b.z() < near) b = a + (b - a) * ((a.z() - near) / (a.z() - b.z()));
  auto pixel = [&](const Eigen::Vector3d& p) {
    // Sub-pixel coordinates for cv::line (shift of 4 bits).
    return cv::Point(static_cast<int>(std::lround(16.0 * (camera.fx * p.x() / p.z() + camera.cx))),
                     static_cast<int>(std::lround(16.0 * (camera.fy * p.y() / p.z() + camera.cy))));
  };
  cv::line(image, pixel(a), pixel(b), bgr, thickness, cv::LINE_AA, 4);
}

// An eye's viewing frustum from its optical centre to a rectangle at `depth_m`.
void draw_frustum(cv::Mat& image, const PinholeCamera& viewer, const Eigen::Isometry3d& world_T_viewer,
                  const PinholeCamera& eye, const Eigen::Isometry3d& world_T_eye, double depth_m,
                  const cv::Scalar& bgr) {
  const Eigen::Matrix3d k_inv = eye.intrinsic_matrix().inverse();
  const double u[4] = {-0.5, eye.width - 0.5, eye.width - 0.5, -0.5};
  const double v[4] = {-0.5, -0.5, eye.height - 0.5, eye.height - 0.5};
  Eigen::Vector3d corner[4];
  for (int i = 0; i < 4; ++i) corner[i] = world_T_eye * (depth_m * (k_inv * Eigen::Vector3d(u[i], v[i], 1.0)));
  const Eigen::Vector3d centre = world_T_eye.translation();
  for (int i = 0; i < 4; ++i) {
    draw_segment(image, viewer, world_T_viewer, centre, corner[i], bgr, 2);
    draw_segment(image, viewer, world_T_viewer, corner[i], corner[(i + 1) % 4], bgr, 2);
  }
}

void label(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.7) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

// Every link's world pose from the simulator, in model order.
std::vector<Eigen::Isometry3d> link_poses(const eyehand::rig::GroundTruth& truth, const eyehand::model::RobotModel& model) {
  std::vector<Eigen::Isometry3d> poses(model.links.size());
  for (std::size_t l = 0; l < poses.size(); ++l) {
    if (!truth.link_pose(model.links[l].name, poses[l])) {
      throw std::runtime_error("view: the simulator has no pose for link '" + model.links[l].name + "'");
    }
  }
  return poses;
}

// One camera (or one eye of the stereo pair) the viewer shows: its frustum in the
// overview and its image below.
struct ViewEye {
  std::string label;        // "left eye", "right eye", or the mono camera's component name
  std::string component;    // the mono camera's, "" for an eye of the pair
  int stereo_eye = -1;      // 0 left, 1 right, -1 a mono camera
  eyehand::render::PinholeCamera camera;
  std::string frame;        // its optical frame, as the ground truth names it
  cv::Scalar colour;
  std::string colour_name;
};

std::vector<ViewEye> view_eyes(eyehand::rig::Rig& rig, const eyehand::rig::GroundTruth& truth) {
  std::vector<ViewEye> eyes;
  if (rig.has_stereo()) {
    const PinholeCamera eye(rig.stereo().spec());
    eyes.push_back({"left eye", "", 0, eye, truth.left_camera_frame(), cv::Scalar(60, 220, 60), "green"});
    eyes.push_back({"right eye", "", 1, eye, truth.right_camera_frame(), cv::Scalar(220, 80, 220), "magenta"});
  }
  const std::pair<cv::Scalar, const char*> colours[] = {
      {cv::Scalar(255, 200, 0), "cyan"}, {cv::Scalar(0, 140, 255), "orange"}, {cv::Scalar(255, 255, 255), "white"}};
  std::size_t monos = 0;
  for (const std::string& name : rig.camera_names()) {
    const std::string frame = truth.camera_frame(name);
    if (frame.empty()) throw std::runtime_error("view: the simulator knows no optical frame of camera '" + name + "'");
    const auto& [colour, colour_name] = colours[std::min<std::size_t>(monos++, 2)];
    eyes.push_back({name, name, -1, PinholeCamera(rig.camera(name).spec()), frame, colour, colour_name});
  }
  if (eyes.empty()) throw std::runtime_error("view: rig '" + rig.config().name + "' has no camera (a stereo camera or kind: camera)");
  return eyes;
}

Eigen::Isometry3d frame_pose(const eyehand::rig::GroundTruth& truth, const std::string& frame) {
  Eigen::Isometry3d pose;
  if (const auto s = truth.link_pose(frame, pose); !s) throw std::runtime_error("view: " + s.to_string());
  return pose;
}

// The viewer's arm script on eyehand's own rig: a sweep around a posture with the hand
// over the table and the gripper, with the LED between its fingers, turned toward the
// head; the first two joints sweep (as in the papers' experiments) and the elbow nods.
bool shipped_arm_motion(eyehand::rig::Rig& rig, double t) {
  const auto& shipped = eyehand::model::shipped_joint_groups().front();  // "arm"
  const auto names = rig.joint_group_names();
  if (std::find(names.begin(), names.end(), shipped.first) == names.end()) return false;
  eyehand::rig::JointGroup& arm = rig.joint_group(shipped.first);
  const auto& joints = arm.spec().joints;
  if (joints.size() != shipped.second.size()) return false;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name != shipped.second[j]) return false;
  }
  const double base[7] = {-0.12, 1.44, -0.26, -1.01, -0.36, -1.49, -0.56};
  const double amplitude[7] = {0.25, 0.15, 0.0, 0.15, 0.0, 0.0, 0.0};
  const double phase[7] = {0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0};
  const double rate[7] = {1.0, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  const double w = 2.0 * M_PI / 8.0;  // one sweep in 8 s
  std::vector<double> q(7);
  for (int j = 0; j < 7; ++j) q[j] = base[j] + amplitude[j] * std::sin(rate[j] * w * t + phase[j]);
  (void)arm.write(eyehand::rig::JointCommand::position(q));
  return true;
}

// Where the third-person camera stands: on eyehand's rig, beside the table opposite the
// head; on another robot, in front of it (+x), above and to the side, framing every
// link of the robot at its initial pose and the cameras.
Eigen::Isometry3d overview_pose(const eyehand::model::RobotModel& model, const std::vector<Eigen::Isometry3d>& links,
                                const std::vector<Eigen::Vector3d>& eyes) {
  if (model.has_link("hand_led") && model.has_link("camera_optical_frame")) {
    return eyehand::render::optical_look_at({0.55, 2.35, 2.1}, {0.2, -0.35, 1.05});
  }
  Eigen::AlignedBox3d box;
  for (const auto& pose : links) box.extend(pose.translation());
  for (const auto& eye : eyes) box.extend(eye);
  const double radius = 0.5 * box.diagonal().norm() + 0.3;
  const Eigen::Vector3d centre = box.center();
  const double distance = radius / std::sin(0.8 * 31.0 * M_PI / 180.0);
  const Eigen::Vector3d from = Eigen::Vector3d(0.8, 0.45, 0.4).normalized();
  return eyehand::render::optical_look_at(centre + distance * from, centre);
}

int run_view(const ViewArgs& a) {
  using namespace eyehand;
  const rig::OutputFolder out_folder = rig::prepare_output_folder(a.out, a.force, "--out", {a.rig});  // a longer earlier run's frames never stay beside these
  cli::StoppableRig rig_ptr(cli::open_moving_rig(a.rig));  // Ctrl-C stops it
  rig::Rig& rig = *rig_ptr;
  rig.activate();
  rig::GroundTruth* truth = rig.ground_truth();
  if (!truth) {
    throw std::runtime_error("view: rig '" + rig.config().name +
                             "' has no simulator (ground truth): the viewer draws the simulated scene; "
                             "use eyehand dump to record a hardware rig's frames");
  }
  const auto model_ptr = rig.model();
  const model::RobotModel& model = *model_ptr;
  const std::vector<ViewEye> eyes = view_eyes(rig, *truth);
  // The third-person view draws the scene the rig's sim backend draws (same settings, the
  // scene's objects, the target LED), without the eyes' noise.
  rig::simb::SceneView scene_view(rig);
  const Eigen::Vector3d target_led(0.3, 0.25, 0.9);  // where a blue target LED sits for the viewer
  rig::TargetPlacer* placer = rig.target_placer();
  if (placer && model.has_link("hand_led")) (void)placer->place(target_led);
  render::PinholeCamera overview = render::PinholeCamera::from_hfov(1280, 720, 62.0 * M_PI / 180.0);
  overview.far_m = 20.0;
  std::vector<Eigen::Vector3d> eyes_at_start;
  for (const ViewEye& e : eyes) eyes_at_start.push_back(frame_pose(*truth, e.frame).translation());
  const Eigen::Isometry3d world_T_overview = overview_pose(model, link_poses(*truth, model), eyes_at_start);
  const bool has_led = model.has_link("hand_led");
  const std::string cyclops = model.has_link("camera_optical_frame") ? "camera_optical_frame" : eyes.front().frame;
  std::string legend;
  for (const ViewEye& e : eyes) legend += (legend.empty() ? "" : ", ") + e.label + " " + e.colour_name;

  std::vector<std::pair<std::string, std::vector<double>>> home;
  for (const auto& name : rig.joint_group_names()) home.emplace_back(name, rig.joint_group(name).last_command());
  const int total_ticks = a.frames * a.every;
  const double tick = rig.tick_seconds();
  int written = 0;
  rig::Observation obs;
  // Written under a temporary name (with the extension FFmpeg picks the container by)
  // and renamed once complete, as every output is.
  const fs::path mp4 = fs::path(a.out) / "view.mp4", mp4_partial = fs::path(a.out) / "view.partial.mp4";
  std::unique_ptr<rig::VideoFileWriter> video;
  for (int tick_index = 0; tick_index < total_ticks; ++tick_index) {
    const double t = static_cast<double>(rig.tick()) * tick;
    protocols::write_scripted_motion(rig, rig.tick(), home);
    const bool shipped = shipped_arm_motion(rig, t);
    if (const rig::Status s = rig.step(); !s) throw std::runtime_error("view: tick " + std::to_string(rig.tick()) + ": " + s.to_string());
    if ((tick_index + 1) % a.every != 0) continue;

    if (const rig::Status s = rig.observe(obs); !s || (rig.has_stereo() && !obs.has_frame)) {
      throw std::runtime_error("view: tick " + std::to_string(rig.tick()) + ": " + s.to_string());
    }
    cv::Mat top = scene_view.render(overview, world_T_overview);
    const std::vector<Eigen::Isometry3d>& links = scene_view.robot_link_poses();
    for (const ViewEye& e : eyes) draw_frustum(top, overview, world_T_overview, e.camera, frame_pose(*truth, e.frame), 0.35, e.colour);
    if (has_led) {  // line of sight: from between the eyes to the hand LED
      draw_segment(top, overview, world_T_overview, frame_pose(*truth, cyclops).translation(),
                   links[model.link_index("hand_led")].translation(), cv::Scalar(0, 220, 255), 1);
    }
    char text[300];
    std::snprintf(text, sizeof text, "eyehand view  %s  t = %.2f s  (third person; frusta: %s%s)", rig.config().name.c_str(),
                  static_cast<double>(rig.tick()) * tick, legend.c_str(), has_led ? "; line of sight: yellow" : "");
    label(top, text, {16, 32});
    label(top, shipped ? "arm: scripted sweep under Bullet physics; head: fixates the red hand LED by ground truth"
                       : "joints: the scripted motion of eyehand dump under Bullet physics",
          {16, 62}, 0.6);
    if (has_led) label(top, "blue: target LED", {16, 90}, 0.6);

    // The cameras' images side by side, at the first one's height, then the overview's width.
    std::vector<cv::Mat> images;
    for (const ViewEye& e : eyes) {
      cv::Mat image;
      if (e.stereo_eye == 0) image = obs.frame.left.clone();
      else if (e.stereo_eye == 1) image = obs.frame.right.clone();
      else if (rig::CameraFrame f; rig.camera(e.component).read(f)) image = f.image.clone();
      else throw std::runtime_error("view: tick " + std::to_string(rig.tick()) + ": camera '" + e.component + "' gave no frame");
      const cv::Point c(image.cols / 2, image.rows / 2);
      cv::line(image, c - cv::Point(10, 0), c + cv::Point(10, 0), cv::Scalar(255, 255, 255), 1);
      cv::line(image, c - cv::Point(0, 10), c + cv::Point(0, 10), cv::Scalar(255, 255, 255), 1);
      label(image, e.label, {12, 28});
      if (!images.empty() && image.rows != images.front().rows) {
        cv::resize(image, image, cv::Size(image.cols * images.front().rows / image.rows, images.front().rows), 0, 0, cv::INTER_AREA);
      }
      images.push_back(image);
    }
    cv::Mat bottom;
    cv::hconcat(images, bottom);
    if (bottom.cols != top.cols) {
      cv::resize(bottom, bottom, cv::Size(top.cols, std::max(1, bottom.rows * top.cols / bottom.cols)), 0, 0, cv::INTER_AREA);
    }
    cv::Mat frame;
    cv::vconcat(top, bottom, frame);
    char name[32];
    std::snprintf(name, sizeof name, "view_%06d.png", written);
    eyehand::write_png_atomic(fs::path(a.out) / name, frame);
    ++written;
    // H.264 in 4:2:0 wants even sides: an odd last row or column is left out of the video.
    const cv::Mat even = frame(cv::Rect(0, 0, frame.cols & ~1, frame.rows & ~1));
    if (written == 1) {
      const double fps = 1.0 / (tick * a.every);
      video = rig::opencv_camera_module().open_h264_mp4(mp4_partial.string(), fps, even.size());
      if (!video) {
        std::cerr << "warning: view: OpenCV's FFmpeg backend cannot write H.264 here (" << mp4.string()
                  << " is not written); the PNG frames are complete\n";
      }
    }
    if (video) video->write(even);
    if (isatty(2)) std::fprintf(stderr, "\rview: frame %d / %d", written, a.frames);
  }
  if (isatty(2)) std::fprintf(stderr, "\n");
  rig.cleanup();
  std::cout << "wrote " << written << " frames to " << a.out << "/view_NNNNNN.png\n";

  if (video) {
    video->close();
    eyehand::publish_file(mp4_partial, mp4);  // fsync, rename, fsync of the folder
    std::cout << "wrote " << mp4.string() << "\n";
  }
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "view", "Render the simulated rig for a person: third-person view with camera frusta above every camera's image",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<ViewArgs>();
      a->rig = eyehand::cli::default_rig_path();
      app.add_option("--rig", a->rig, "Rig description (.yaml) or URDF")->capture_default_str();
      eyehand::cli::add_release_flag(app);
      app.add_option("--out", a->out, "Output folder (created; must be empty unless --force)")->required();
      eyehand::cli::add_force_flag(app, a->force);
      app.add_option("--frames", a->frames, "Frames to write")->capture_default_str()->check(eyehand::cli::positive_count());
      app.add_option("--every", a->every, "Write one frame every K control ticks")
          ->capture_default_str()
          ->check(eyehand::cli::positive_count());
      return [a] { return run_view(*a); };
    });
