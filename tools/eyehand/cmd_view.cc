// eyehand view: renders, for a person to look at, what the simulated rig does: a
// third-person view of the whole rig with both camera frusta and the LEDs, above the two
// eye images, one PNG per written frame (and an MP4 when ffmpeg is installed).
//
// The arm follows a scripted motion under Bullet physics (PD position control); the
// head is pointed at the hand LED by a geometric look-at computed from the simulator's
// ground truth (not by the vision pipeline), as the overlay says.
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"

#include "rig/atomic_file.h"
#include "rig/load.h"
#include "rig/rig_config.h"
#include "model/kinematics.h"
#include "sim/physics_world.h"
#include "sim/position_servo.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "model/robot_model.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// What the viewer needs from --rig: the model and the stereo camera.
struct ViewRig {
  std::shared_ptr<const eyehand::model::RobotModel> model;
  PinholeCamera eye;
  std::string left_frame = "camera_left_optical_frame";
  std::string right_frame = "camera_right_optical_frame";
  double tick_seconds = 0.040;
  Eigen::Vector4d target_rgba{0.1, 0.2, 1.0, 1.0};
  double target_radius = 0.012;
};

// The one place the viewer reads --rig: a rig description (.yaml/.yml, its sim
// backend's URDF and stereo component) or a bare URDF with the default Bumblebee2-like
// camera (640x480, 50 deg horizontal field of view).
ViewRig load_view_rig(const fs::path& rig_arg) {
  ViewRig rig;
  rig.eye = PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0);
  const std::string ext = rig_arg.extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    const auto config = eyehand::rig::load_rig_config(rig_arg);
    rig.model = std::make_shared<const eyehand::model::RobotModel>(eyehand::model::load_urdf(eyehand::rig::model_urdf(config)));
    const auto backend = config.backends.find("sim");
    const auto target = backend->second.section("target");
    rig.target_radius = target.get<double>("radius", rig.target_radius);
    const auto rgba = target.get<std::vector<double>>("rgba", {});
    if (rgba.size() == 4) rig.target_rgba = Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
    rig.tick_seconds = config.tick_seconds;
    if (const auto* stereo = config.find("stereo")) {
      const auto& p = stereo->params;
      rig.eye.width = p.get<int>("width", rig.eye.width);
      rig.eye.height = p.get<int>("height", rig.eye.height);
      rig.eye.fx = p.get<double>("fx", rig.eye.fx);
      rig.eye.fy = p.get<double>("fy", rig.eye.fy);
      rig.eye.cx = p.get<double>("cx", rig.eye.cx);
      rig.eye.cy = p.get<double>("cy", rig.eye.cy);
      rig.left_frame = p.get<std::string>("left_frame", rig.left_frame);
      rig.right_frame = p.get<std::string>("right_frame", rig.right_frame);
    }
    rig.eye.validate();
  } else {
    rig.model = std::make_shared<const eyehand::model::RobotModel>(eyehand::model::load_urdf(rig_arg));
  }
  return rig;
}

// world_T_optical of a camera at `eye` looking at `target`, world z up.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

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

// Turns pan and tilt so that the cyclopean optical axis (the frame between the eyes)
// passes through target_world; the pan/tilt corrections of SPEC section 2, iterated
// because the pan axis is offset from the cameras.
void look_at_target(const eyehand::model::Kinematics& kin, int cyclops_link, int pan_q, int tilt_q,
                    Eigen::VectorXd& q, const Eigen::Vector3d& target_world) {
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p = kin.link_pose(q, cyclops_link).inverse() * target_world;
    const double d_pan = -std::atan2(p.x(), p.z());
    const double d_tilt = -std::atan2(p.y(), std::hypot(p.x(), p.z()));
    q[pan_q] += d_pan;
    q[tilt_q] += d_tilt;
    if (std::abs(d_pan) + std::abs(d_tilt) < 1e-9) break;
  }
  q = kin.clamp(q);
}

int run_view(const ViewArgs& a) {
  using namespace eyehand;
  rig::prepare_output_folder(a.out, a.force);  // a longer earlier run's frames never stay beside these
  ViewRig rig = load_view_rig(a.rig);
  const model::RobotModel& model = *rig.model;
  const model::Kinematics kin(rig.model);
  sim::PhysicsWorld world(rig.model);

  auto q_of = [&](const std::string& joint) { return kin.q_index(model.joint_index(joint)); };
  const int pan_q = q_of("head_pan_joint"), tilt_q = q_of("head_tilt_joint");
  const int led_link = model.link_index("hand_led");
  const int left_link = model.link_index(rig.left_frame), right_link = model.link_index(rig.right_frame);
  const int cyclops_link =
      model.has_link("camera_optical_frame") ? model.link_index("camera_optical_frame") : left_link;
  std::vector<int> arm_q;
  for (int j = 1; j <= 7; ++j) arm_q.push_back(q_of("arm_joint_" + std::to_string(j)));

  // Scripted motion around a posture with the hand over the table and the gripper, with
  // the LED between its fingers, turned toward the head: the first two joints sweep (as
  // in the papers' experiments) and the elbow nods.
  const double base[7] = {-0.12, 1.44, -0.26, -1.01, -0.36, -1.49, -0.56};
  const double amplitude[7] = {0.25, 0.15, 0.0, 0.15, 0.0, 0.0, 0.0};
  const double phase[7] = {0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0};
  const double rate[7] = {1.0, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  auto arm_targets = [&](double t, Eigen::VectorXd& q) {
    const double w = 2.0 * M_PI / 8.0;  // one sweep in 8 s
    for (int j = 0; j < 7; ++j) q[arm_q[j]] = base[j] + amplitude[j] * std::sin(rate[j] * w * t + phase[j]);
  };
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kin.dof());
  arm_targets(0.0, q);
  look_at_target(kin, cyclops_link, pan_q, tilt_q, q, kin.link_pose(q, led_link).translation());
  world.set_joint_positions(q);
  sim::PositionServo servo(world);
  servo.hold(q);

  render::Renderer renderer(model);
  const Eigen::Vector3d target_led(0.3, 0.25, 0.9);  // where a blue target LED sits for the viewer
  renderer.set_marker("target_led", target_led, rig.target_radius, rig.target_rgba, true);
  PinholeCamera overview = PinholeCamera::from_hfov(1280, 720, 62.0 * M_PI / 180.0);
  overview.far_m = 20.0;
  // From beside the table, opposite the head: the table, the arm on its pedestal and the
  // head on its post all in view, the head looking toward this camera's side.
  const Eigen::Isometry3d world_T_overview = look_at({0.55, 2.35, 2.1}, {0.2, -0.35, 1.05});

  const int total_ticks = a.frames * a.every;
  const double tick = world.options().tick();
  int written = 0;
  for (int tick_index = 0; tick_index < total_ticks; ++tick_index) {
    const double t = world.time();
    Eigen::VectorXd targets = world.joint_state().position;
    arm_targets(t, targets);
    // Head: geometric look-at of the hand LED where physics has it now.
    const std::vector<Eigen::Isometry3d> poses_now = world.link_poses();
    Eigen::VectorXd q_now = world.joint_state().position;
    look_at_target(kin, cyclops_link, pan_q, tilt_q, q_now, poses_now[led_link].translation());
    targets[pan_q] = q_now[pan_q];
    targets[tilt_q] = q_now[tilt_q];
    servo.set_targets(targets);
    sim::step_tick(world, servo);
    if ((tick_index + 1) % a.every != 0) continue;

    const std::vector<Eigen::Isometry3d> links = world.link_poses();
    const render::StereoImages eyes = renderer.render_stereo(rig.eye, links[left_link], links[right_link], links);
    cv::Mat top = renderer.render_color(overview, world_T_overview, links);
    draw_frustum(top, overview, world_T_overview, rig.eye, links[left_link], 0.35, cv::Scalar(60, 220, 60));
    draw_frustum(top, overview, world_T_overview, rig.eye, links[right_link], 0.35, cv::Scalar(220, 80, 220));
    // Line of sight: from between the eyes to the hand LED.
    draw_segment(top, overview, world_T_overview, links[cyclops_link].translation(), links[led_link].translation(),
                 cv::Scalar(0, 220, 255), 1);
    char text[160];
    std::snprintf(text, sizeof text, "eyehand view  t = %.2f s  (third person; eye frusta: left green, right magenta; line of sight: yellow)",
                  world.time());
    label(top, text, {16, 32});
    label(top, "arm: scripted motion under Bullet physics; head: geometric look-at of the red hand LED (ground truth)",
          {16, 62}, 0.6);
    label(top, "blue: target LED", {16, 90}, 0.6);

    cv::Mat left = eyes.left.clone(), right = eyes.right.clone();
    for (cv::Mat* eye : {&left, &right}) {
      const cv::Point c(eye->cols / 2, eye->rows / 2);
      cv::line(*eye, c - cv::Point(10, 0), c + cv::Point(10, 0), cv::Scalar(255, 255, 255), 1);
      cv::line(*eye, c - cv::Point(0, 10), c + cv::Point(0, 10), cv::Scalar(255, 255, 255), 1);
    }
    label(left, "left eye", {12, 28});
    label(right, "right eye", {12, 28});
    cv::Mat bottom;
    cv::hconcat(left, right, bottom);
    if (bottom.cols != top.cols) {
      cv::resize(bottom, bottom, cv::Size(top.cols, bottom.rows * top.cols / bottom.cols), 0, 0, cv::INTER_AREA);
    }
    cv::Mat frame;
    cv::vconcat(top, bottom, frame);
    char name[32];
    std::snprintf(name, sizeof name, "view_%06d.png", written);
    eyehand::rig::write_png_atomic(fs::path(a.out) / name, frame);
    ++written;
    if (isatty(2)) std::fprintf(stderr, "\rview: frame %d / %d", written, a.frames);
  }
  if (isatty(2)) std::fprintf(stderr, "\n");
  std::cout << "wrote " << written << " frames to " << a.out << "/view_NNNNNN.png\n";

  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    const double fps = 1.0 / (tick * a.every);
    const std::string cmd = "ffmpeg -y -loglevel error -framerate " + std::to_string(fps) + " -i '" +
                            (fs::path(a.out) / "view_%06d.png").string() +
                            "' -c:v libx264 -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" +
                            (fs::path(a.out) / "view.mp4").string() + "'";
    if (std::system(cmd.c_str()) == 0) {
      std::cout << "wrote " << (fs::path(a.out) / "view.mp4").string() << "\n";
    } else {
      std::cerr << "view: ffmpeg failed; the PNG frames are complete\n";
    }
  }
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "view", "Render the simulated rig for a person: third-person view with camera frusta above both eye images",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<ViewArgs>();
      a->rig = eyehand::cli::default_rig_path();
      app.add_option("--rig", a->rig, "Rig description (.yaml) or URDF")->capture_default_str();
      app.add_option("--out", a->out, "Output folder (created; must be empty unless --force)")->required();
      eyehand::cli::add_force_flag(app, a->force);
      app.add_option("--frames", a->frames, "Frames to write")->capture_default_str()->check(eyehand::cli::positive_count());
      app.add_option("--every", a->every, "Write one frame every K control ticks")
          ->capture_default_str()
          ->check(eyehand::cli::positive_count());
      return [a] { return run_view(*a); };
    });
