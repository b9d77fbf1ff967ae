#include "tools/twin/digital_twin.h"

#include "model/robot_model.h"
#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/backends/common/device_joints.h"
#include "rig/backends/common/tick_pacer.h"
#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/backends/ptu/ptu_protocol.h"
#include "rig/emulators/dynamixel_emulator.h"
#include "rig/emulators/ptu_emulator.h"
#include "rig/load.h"
#include "rig/output_folder.h"
#include "sim/render/calibration_board.h"
#include "tools/protocols/calibration_report.h"
#include "tools/twin/twin_rig_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace eyehand::twin {
namespace fs = std::filesystem;
namespace dxl = rig::dynamixel;
using rig::emulators::DynamixelModel;
using rig::emulators::PtuModel;

namespace {
// A prismatic joint is driven through a gear (a servo turning a pinion): its largest
// stroke is this many radians of the servo.
constexpr double kPrismaticServoRad = 2.5;

double ptu_rad_per_count() {
  static const double r = rig::ptu::arcsec_to_rad(rig::emulators::PtuAxisConfig{}.resolution_arcsec);
  return r;
}

// A servo's position in counts for a joint value, and back, through the joint's mapping.
double servo_counts(const rig::device::JointMapping& m, double joint) {
  return m.to_motor(joint) / dxl::kRadPerCount + dxl::kCentreCount;
}
double servo_joint(const rig::device::JointMapping& m, double counts) {
  return m.to_joint((counts - dxl::kCentreCount) * dxl::kRadPerCount);
}

double steady_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

struct DigitalTwin::Served {
  std::string group;
  bool ptu = false;
  std::vector<rig::JointSpec> joints;
  std::vector<std::uint8_t> ids;               // Dynamixel: one servo per joint
  std::vector<rig::device::JointMapping> maps; // joint = sign * motor / gear_ratio + offset
  std::vector<double> command;                 // what the simulator was last told
  std::vector<double> position, velocity;      // the simulator's joints at the last tick
};

namespace {
// Fingers against an object. The simulator's position servo is tuned for tracking (its
// stiffness times the few millimetres a finger is held short of its goal is a newton or
// two), so a finger the twin finds stopped short of its goal is modelled as the servo
// would have it: in current-based position mode (5) it squeezes with its goal current,
// which the simulator gets as an effort; in position mode the emulated servo pushes with
// its current limit and latches an overload after its overload time. Fingers only: an
// arm joint held by a collision is not modelled.
constexpr double kStoppedShortM = 1e-3;   // m short of the goal
constexpr double kStillMPerS = 5e-3;      // m/s
// XM430-W350: 4.1 N m stall torque at 2.3 A (12 V), the torque per amp of its current.
constexpr double kNewtonMetresPerAmp = 4.1 / 2.3;

bool stopped_short(const rig::JointSpec& j, double goal, double position, double velocity) {
  return j.kind == rig::JointKind::kPrismatic && std::abs(goal - position) > kStoppedShortM && std::abs(velocity) < kStillMPerS;
}
int direction(double from, double to) { return to > from ? 1 : -1; }
}  // namespace

DigitalTwin::DigitalTwin(TwinOptions options) : options_(std::move(options)) {
  out_.emplace(rig::prepare_output_folder(options_.out, options_.force, "--out", {options_.rig}));
  const rig::RigConfig source = rig::rig_config_for(options_.rig);
  for (const auto& c : source.components) {
    if (c.backend != "sim")
      throw std::runtime_error("twin: component '" + c.name + "' of " + options_.rig + " runs on backend '" + c.backend +
                               "'; the twin serves a simulated rig (every component on backend sim)");
  }
  rig_ = rig::open_rig(options_.rig);
  if (!rig_->has_stereo()) throw std::runtime_error("twin: " + options_.rig + " has no stereo camera to serve");
  rig_->activate();
  start_devices();
  const fs::path calibration = options_.out / "calibration";
  fs::create_directories(calibration);
  calibrate_camera(calibration);
  stream_ = std::make_unique<FrameStreamServer>(options_.out / "stereo.sock", options_.out / "stereo.stamps",
                                                options_.stream);
  TwinRigFile file;
  file.source = source;
  file.ptu_port = ptu_ ? options_.out / "ptu" : fs::path();
  file.ptu_baud = options_.ptu_baud;
  file.dynamixel_port = dynamixel_ ? options_.out / "dynamixel" : fs::path();
  file.dynamixel_baud = options_.dynamixel_baud;
  for (const Served& s : served_) {
    TwinGroup g{s.group, s.ptu, {}};
    for (std::size_t i = 0; i < s.joints.size(); ++i) {
      g.joints.push_back({s.joints[i].name, s.ptu ? 0 : s.ids[i], s.maps[i].gear_ratio,
                          s.joints[i].kind == rig::JointKind::kPrismatic, s.joints[i].max_velocity});
    }
    file.groups.push_back(g);
  }
  file.camera = rig_->stereo().name();
  file.stream = stream_->url();
  file.stamps = options_.out / "stereo.stamps";
  file.ffmpeg_options = stream_->ffmpeg_options();
  file.calibration = calibration / "stereo.yml";
  rig_file_ = options_.out / "twin.yaml";
  write_twin_rig_file(file, rig_file_);  // last: the twin is ready
}

DigitalTwin::~DigitalTwin() {
  stream_.reset();
  std::error_code ec;
  for (const auto& l : links_) fs::remove(l, ec);
  ptu_.reset();
  dynamixel_.reset();
  if (rig_) {
    try {
      rig_->cleanup();
    } catch (...) {  // a destructor reports nothing; the rig's own destructor releases the rest
    }
  }
}

void DigitalTwin::start_devices() {
  rig::Observation obs;
  if (const rig::Status s = rig_->observe(obs); !s) throw std::runtime_error("twin: first observation: " + s.message());
  std::vector<rig::emulators::DynamixelServoConfig> servos;
  std::uint8_t next_id = 1;
  for (const std::string& name : rig_->joint_group_names()) {
    Served s;
    s.group = name;
    s.joints = rig_->joint_group(name).spec().joints;
    const std::vector<double>& q = obs.joint_state(name).position;
    s.command = q;
    s.position = q;
    s.velocity = obs.joint_state(name).velocity;
    if (name == "head") {
      if (s.joints.size() != 2) throw std::runtime_error("twin: the head has " + std::to_string(s.joints.size()) +
                                                         " joints; a PTU serves two (pan, tilt)");
      rig::emulators::PtuConfig config;
      rig::emulators::PtuAxisConfig* axes[2] = {&config.pan, &config.tilt};
      for (int a = 0; a < 2; ++a) {
        axes[a]->min_counts = static_cast<long>(std::ceil(s.joints[a].lower / ptu_rad_per_count()));
        axes[a]->max_counts = static_cast<long>(std::floor(s.joints[a].upper / ptu_rad_per_count()));
        s.maps.push_back({});
      }
      s.ptu = true;
      ptu_ = rig::emulators::make_ptu_emulator(config, {options_.ptu_baud, rig_->config().seed, {}});
      // Taken over where the simulated head stands (its targets too), not sent home.
      const double r = ptu_rad_per_count();
      ptu_->with_model<PtuModel>([&](PtuModel& m) { m.drive({q[0] / r, q[1] / r}, {0, 0}, steady_s()); });
    } else {
      for (std::size_t j = 0; j < s.joints.size(); ++j) {
        const rig::JointSpec& js = s.joints[j];
        rig::device::JointMapping m;
        if (js.kind == rig::JointKind::kPrismatic) {
          m.gear_ratio = kPrismaticServoRad / std::max({std::abs(js.lower), std::abs(js.upper), 1e-6});
        } else if (js.lower < -std::numbers::pi || js.upper > std::numbers::pi) {
          throw std::runtime_error("twin: joint '" + js.name + "' turns further than one servo turn");
        }
        rig::emulators::DynamixelServoConfig c;
        c.id = next_id++;
        c.return_delay = 0;  // as a lab sets them up ("Bringing up real hardware" in docs/hardware.md)
        c.initial_position = static_cast<std::int32_t>(std::lround(servo_counts(m, q[j])));
        c.min_position = static_cast<std::int32_t>(std::ceil(servo_counts(m, js.lower)));
        c.max_position = static_cast<std::int32_t>(std::floor(servo_counts(m, js.upper)));
        const double v = js.max_velocity > 0 ? js.max_velocity : 2.0;
        c.velocity_limit = static_cast<std::uint32_t>(std::ceil(v * m.gear_ratio / dxl::kVelocityUnit));
        servos.push_back(c);
        s.ids.push_back(c.id);
        s.maps.push_back(m);
      }
    }
    served_.push_back(std::move(s));
  }
  if (!servos.empty()) {
    dynamixel_ = rig::emulators::make_dynamixel_emulator(servos, {options_.dynamixel_baud, rig_->config().seed + 1, {}});
  }
  // Fixed names in the output folder, as /dev/serial/by-id/ names are.
  for (auto [emu, name] : {std::pair{ptu_.get(), "ptu"}, std::pair{dynamixel_.get(), "dynamixel"}}) {
    if (!emu) continue;
    fs::create_symlink(emu->device_path(), options_.out / name);
    links_.push_back(options_.out / name);
  }
}

void DigitalTwin::calibrate_camera(const fs::path& dir) {
  const rig::StereoSpec spec = rig_->stereo().spec();
  if (!options_.calibrate) {
    // The exact camera, in the same file format: a rectification that changes nothing.
    vision::StereoCalibrationResult exact;
    exact.image_size = cv::Size(spec.width, spec.height);
    exact.M1 = (cv::Mat_<double>(3, 3) << spec.fx, 0, spec.cx, 0, spec.fy, spec.cy, 0, 0, 1);
    exact.M2 = exact.M1.clone();
    exact.D1 = cv::Mat::zeros(1, 5, CV_64F);
    exact.D2 = exact.D1.clone();
    exact.R = cv::Mat::eye(3, 3, CV_64F);
    exact.T = (cv::Mat_<double>(3, 1) << -spec.baseline_m, 0, 0);
    exact.R1 = exact.R.clone();
    exact.R2 = exact.R.clone();
    exact.P1 = (cv::Mat_<double>(3, 4) << spec.fx, 0, spec.cx, 0, 0, spec.fy, spec.cy, 0, 0, 0, 1, 0);
    exact.P2 = exact.P1.clone();
    exact.P2.at<double>(0, 3) = -spec.fx * spec.baseline_m;
    vision::write_stereo_calibration(exact, dir / "stereo.yml");
    return;
  }
  // The chessboard before the twin's own camera model (intrinsics and baseline of its
  // stereo component), calibrated as `eyehand calibrate` calibrates a lab's camera.
  render::RenderOptions ro;
  ro.ground = false;
  ro.specular = 0;
  ro.ambient = 0.6;
  const render::CalibrationBoard board;
  render::Renderer renderer(render::calibration_board_model(board, dir / "board"), ro);
  const render::PinholeCamera camera(spec);
  std::vector<vision::ImagePair> pairs;
  const auto views = render::render_calibration_views(renderer, board, camera, spec.baseline_m, 20, rig_->config().seed);
  for (const char* eye : {"left", "right"}) fs::create_directories(dir / "pairs" / eye);
  for (const auto& v : views) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", pairs.size());
    write_png_atomic(dir / "pairs" / "left" / name, v.left);
    write_png_atomic(dir / "pairs" / "right" / name, v.right);
    pairs.push_back({name, v.left, v.right});
  }
  const vision::ChessboardSpec spec_board{{board.squares_x - 1, board.squares_y - 1}, board.square_m};
  stats_.calibration_rms_px = protocols::calibrate_and_report(pairs, spec_board, dir).rms_px;
}

void DigitalTwin::tick() {
  // The devices' targets become the simulator's commands.
  for (Served& s : served_) {
    if (s.ptu) {
      ptu_->with_model<PtuModel>([&](PtuModel& m) {
        // The unit's own profile toward its target: its PS/TS speeds and PA/TA
        // accelerations shape the simulated head's motion as they would the real one's.
        const double r = ptu_rad_per_count();
        const std::array<double, 2> c = m.profile_counts();
        s.command = {s.maps[0].to_joint(c[0] * r), s.maps[1].to_joint(c[1] * r)};
      });
    } else {
      bool squeeze = true, stopped = false;  // every finger in current-based mode, one stopped short
      std::vector<double> effort(s.ids.size(), 0.0);
      dynamixel_->with_model<DynamixelModel>([&](DynamixelModel& m) {
        for (std::size_t j = 0; j < s.ids.size(); ++j) {
          // A servo without torque (or with an error latched) commands nothing: the
          // simulator holds where it was last told.
          if (m.holding(s.ids[j]))
            s.command[j] = servo_joint(s.maps[j], m.goal_position(s.ids[j]));
          const rig::JointSpec& js = s.joints[j];
          squeeze = squeeze && js.kind == rig::JointKind::kPrismatic && m.holding(s.ids[j]) &&
                    m.operating_mode(s.ids[j]) == dxl::kCurrentBasedPositionMode;
          // An arm group, or fingers not all in current-based mode, takes positions only.
          if (!squeeze || std::abs(s.command[j] - s.position[j]) <= kStoppedShortM) continue;
          stopped = stopped || stopped_short(js, s.command[j], s.position[j], s.velocity[j]);
          // The goal current as a force at the finger: torque through the pinion's gear.
          double f = m.push_current_a(s.ids[j]) * kNewtonMetresPerAmp * s.maps[j].gear_ratio;
          if (js.max_effort > 0) f = std::min(f, js.max_effort);
          effort[j] = direction(s.position[j], s.command[j]) * f;
        }
      });
      if (squeeze && stopped) {
        if (const rig::Status st = rig_->write(s.group, rig::JointCommand::effort(effort)); !st)
          throw std::runtime_error("twin: commanding '" + s.group + "': " + st.message());
        continue;
      }
    }
    if (const rig::Status st = rig_->write(s.group, rig::JointCommand::position(s.command)); !st)
      throw std::runtime_error("twin: commanding '" + s.group + "': " + st.message());
  }
  if (const rig::Status st = rig_->step(); !st) throw std::runtime_error("twin: simulator step: " + st.message());
  rig::Observation obs;
  if (const rig::Status st = rig_->observe(obs); !st) throw std::runtime_error("twin: observation: " + st.message());
  // This instant is what the devices report from now on and when the frame was exposed.
  const auto now = std::chrono::steady_clock::now();
  const double now_s = std::chrono::duration<double>(now.time_since_epoch()).count();
  for (Served& s : served_) {
    const rig::JointGroupState& st = obs.joint_state(s.group);
    if (s.ptu) {
      const double r = ptu_rad_per_count();
      ptu_->with_model<PtuModel>([&](PtuModel& m) {
        m.drive({s.maps[0].to_motor(st.position[0]) / r, s.maps[1].to_motor(st.position[1]) / r},
                {s.maps[0].to_motor(st.velocity[0]) / r, s.maps[1].to_motor(st.velocity[1]) / r}, now_s);
      });
    } else {
      dynamixel_->with_model<DynamixelModel>([&](DynamixelModel& m) {
        for (std::size_t j = 0; j < s.ids.size(); ++j) {
          const double counts = servo_counts(s.maps[j], st.position[j]);
          const int pushing = stopped_short(s.joints[j], s.command[j], st.position[j], st.velocity[j])
                                  ? direction(counts, servo_counts(s.maps[j], s.command[j]))
                                  : 0;
          m.drive(s.ids[j], counts, s.maps[j].to_motor(st.velocity[j]) / dxl::kRadPerCount, now_s, pushing);
        }
      });
    }
    s.position = st.position;
    s.velocity = st.velocity;
  }
  if (camera_unplugged_ && stream_) {
    std::unique_ptr<FrameStreamServer> gone;
    {
      const std::lock_guard<std::mutex> lock(stats_mutex_);  // stats() reads the stream too
      stats_.stream = stream_->stats();
      gone = std::move(stream_);
    }
  }
  if (obs.has_frame && stream_) {
    cv::Mat both;
    cv::hconcat(obs.frame.left, obs.frame.right, both);
    stream_->publish(both, std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count());
  }
}

void DigitalTwin::run(const std::atomic<bool>& stop, const std::function<void(const TwinStats&)>& every_second) {
  // The reporter: once a second, until run() returns (however it returns).
  struct Reporter {
    std::mutex mutex;
    std::condition_variable ended;
    bool done = false;
    std::thread thread;
    ~Reporter() {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        done = true;
      }
      ended.notify_all();
      if (thread.joinable()) thread.join();
    }
  } reporter;
  if (every_second) {
    reporter.thread = std::thread([this, &reporter, &every_second] {
      auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      std::unique_lock<std::mutex> lock(reporter.mutex);
      while (!reporter.ended.wait_until(lock, next, [&] { return reporter.done; })) {
        lock.unlock();
        every_second(stats());
        lock.lock();
        next += std::chrono::seconds(1);
      }
    });
  }
  rig::device::TickPacer pacer(rig_->tick_seconds());
  const double tick_s = rig_->tick_seconds();
  double expected = 0;
  while (!stop) {
    pacer.wait();
    const double start = steady_s();
    const bool late = expected > 0 && start > expected + tick_s;
    expected = std::max(expected + tick_s, start);
    tick();
    const double step_s = steady_s() - start;
    {
      const std::lock_guard<std::mutex> lock(stats_mutex_);
      if (late) ++stats_.late_ticks;
      ++stats_.ticks;
      step_times_.add(step_s);
    }
    if (stream_) {
      if (const std::string e = stream_->error(); !e.empty()) throw std::runtime_error("twin: " + e);
    }
  }
}

TwinStats DigitalTwin::stats() const {
  TwinStats s;
  rig::device::DurationQuantiles steps;
  {
    const std::lock_guard<std::mutex> lock(stats_mutex_);
    s = stats_;
    steps = step_times_;
    if (stream_) s.stream = stream_->stats();
  }
  s.step_ms_median = steps.quantile(0.5) * 1e3;
  s.step_ms_p99 = steps.quantile(0.99) * 1e3;
  return s;
}

}  // namespace eyehand::twin
