#include "tools/protocols/dump.h"

#include "model/core/number_text.h"
#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/rig.h"
#include "rig/seed.h"
#include "tools/protocols/tracking.h"
#include "vision/fixation.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {
using namespace eyehand::rig;

void DumpOptions::validate() const {
  if (out_dir.empty()) throw std::invalid_argument("dump: out_dir is empty");
  if (frames < 1) throw std::invalid_argument("dump: frames = " + std::to_string(frames) + " must be >= 1");
  if (every < 1) throw std::invalid_argument("dump: every = " + std::to_string(every) + " must be >= 1");
}

std::string rig_file_hash(const std::filesystem::path& rig_arg) {
  std::filesystem::path file = rig_arg;
  if (std::filesystem::is_directory(file)) file /= "manifest.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string s = bytes.str();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, fnv1a64(s.data(), s.size()));
  return hex;
}

void write_scripted_motion(Rig& rig, std::uint64_t tick,
                           const std::vector<std::pair<std::string, std::vector<double>>>& home) {
  const double t = static_cast<double>(tick) * rig.tick_seconds();  // s
  // The rig's roles name the hand marker and the cyclopean frame the head follows.
  const rig::ExperimentRoles roles = rig.config().experiment_roles();
  for (const auto& [name, q0] : home) {
    JointGroup& g = rig.joint_group(name);
    const auto& joints = g.spec().joints;
    std::vector<double> q = q0;
    if (name == roles.arm_group) {
      // Periods 6.4, 8.9, 11.3, 13.8 s: incommensurate, so the hand covers an area.
      for (std::size_t i = 0; i < q.size() && i < 4; ++i) {
        const double amplitude = std::min(0.25, 0.25 * (joints[i].upper - joints[i].lower));
        q[i] = q0[i] + amplitude * std::sin(2 * M_PI * t / (6.4 + 2.45 * static_cast<double>(i)));
      }
    } else if (name == roles.gaze_group && q.size() >= 2) {
      GroundTruth* truth = rig.ground_truth();
      Eigen::Isometry3d hand_link;
      Eigen::Isometry3d eye;
      JointGroupState s;
      if (truth && !roles.optical_frame.empty() && truth->link_pose(roles.marker_link, hand_link) &&
          truth->link_pose(roles.optical_frame, eye) && g.read(s)) {
        const Eigen::Vector3d hand = hand_link * roles.marker_offset;
        // The fixation rule of the spec (vision/fixation.h): turn by the angles that put
        // the hand on the cyclopean axis, with the rig's signs from the experiments' config.
        const Eigen::Vector3d c = eye.inverse() * hand;
        if (c.z() > 0) {
          const vision::FixationConfig& signs = experiment_hand_eye_config().fixation;
          const Eigen::Vector2d turn = vision::FixationController::line_of_sight_correction(c);
          q[0] = s.position[0] + signs.pan_sign * turn[0];
          q[1] = s.position[1] + signs.tilt_sign * turn[1];
        } else {
          q = g.last_command();
        }
      } else {
        q[0] = q0[0] + 0.15 * std::sin(2 * M_PI * t / 9.0);
        q[1] = q0[1] + 0.08 * std::sin(2 * M_PI * t / 7.0);
      }
    }
    (void)g.write(JointCommand::position(q));  // clamped to limits; a fault shows in observe()
  }
}

namespace {

std::string frame_file(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d.png", index);
  return buf;
}

}  // namespace

DumpSummary run_dump(Rig& rig, const DumpOptions& options) {
  options.validate();
  const std::filesystem::path& out = options.out_dir;
  std::error_code ec;
  if (std::filesystem::exists(out) && !std::filesystem::is_empty(out, ec)) {
    throw std::runtime_error("dump: output folder '" + out.string() + "' exists and is not empty");
  }
  if (rig.lifecycle_state() != LifecycleState::kActive) rig.activate();
  const std::vector<std::string> monos = rig.camera_names();
  if (!rig.has_stereo() && monos.empty()) throw std::runtime_error("dump: rig '" + rig.config().name + "' has no camera");
  std::vector<std::filesystem::path> folders;
  if (rig.has_stereo()) folders = {out / "left", out / "right"};
  for (const auto& name : monos) folders.push_back(out / "cameras" / name);
  for (const auto& folder : folders) std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error("dump: cannot create '" + out.string() + "': " + ec.message());
  auto write_png = [](const std::filesystem::path& file, const cv::Mat& image) {
    std::vector<unsigned char> png;
    if (!eyehand::encode_image(".png", image, png)) throw std::runtime_error("dump: cannot encode a PNG");
    write_file_atomic(file, png.data(), png.size(), Durability::kLater);  // synced before the manifest
  };

  std::vector<std::pair<std::string, std::vector<double>>> home;
  for (const auto& name : rig.joint_group_names()) home.emplace_back(name, rig.joint_group(name).last_command());

  // Column names: joint names, prefixed by the group where two groups share one.
  std::vector<std::string> columns;
  std::set<std::string> seen, duplicate;
  for (const auto& [group, q] : home) {
    for (const auto& j : rig.joint_group(group).spec().joints) {
      if (!seen.insert(j.name).second) duplicate.insert(j.name);
    }
  }
  for (const auto& [group, q] : home) {
    for (const auto& j : rig.joint_group(group).spec().joints) columns.push_back(duplicate.count(j.name) ? group + "." + j.name : j.name);
  }

  AtomicFileStream csv(out / "frames.csv");
  csv << "frame,tick,stamp_s,time_ns,sequence,status";
  for (const auto& c : columns) csv << ',' << c;
  csv << '\n';

  DumpSummary summary;
  summary.frames_requested = options.frames;
  Observation obs;
  CameraFrame mono;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < options.frames; ++i) {
    bool ended = false;
    for (int k = 0; i > 0 && k < options.every; ++k) {
      write_scripted_motion(rig, rig.tick(), home);
      const Status s = rig.step();
      if (s.code() == StatusCode::kEndOfStream) {
        ended = true;
        break;
      }
      if (s.code() == StatusCode::kEmergencyStop) throw std::runtime_error("dump: tick " + std::to_string(rig.tick()) + ": " + s.message());
      if (!s) {
        summary.problems.push_back("tick " + std::to_string(rig.tick()) + ": " + s.to_string());
        ++summary.failed_steps;
      }
    }
    if (ended) {
      summary.ended_early = true;
      break;
    }
    const Status s = rig.observe(obs);
    if (!s) summary.problems.push_back("tick " + std::to_string(rig.tick()) + ": " + s.to_string());
    if (obs.has_frame) {
      write_png(out / "left" / frame_file(i), obs.frame.left);
      write_png(out / "right" / frame_file(i), obs.frame.right);
    }
    // Mono cameras are read beside the observation; without a stereo pair the first one
    // stands for the frame (its stamp in frames.csv, its gaps counted as missing).
    bool has_frame = obs.has_frame;
    SampleStamp stamp = obs.has_frame ? obs.frame.stamp : (obs.joints.empty() ? SampleStamp{} : obs.joints[0].state.stamp);
    for (std::size_t c = 0; c < monos.size(); ++c) {
      const Status ms = rig.camera(monos[c]).read(mono);
      const bool got = ms.is_ok() || ms.code() == StatusCode::kStale;
      if (!ms) summary.problems.push_back("tick " + std::to_string(rig.tick()) + ": " + ms.to_string());
      if (got) write_png(out / "cameras" / monos[c] / frame_file(i), mono.image);
      if (c == 0 && !rig.has_stereo()) {
        has_frame = got;
        if (got) stamp = mono.stamp;
      }
    }
    ++(has_frame ? summary.frames_written : summary.frames_missing);
    csv << i << ',' << obs.tick << ',' << exact_number(stamp.seconds()) << ',' << stamp.time_ns << ',' << stamp.sequence << ','
        << status_code_name(s.code());
    for (const auto& g : obs.joints) {
      for (double q : g.state.position) csv << ',' << exact_number(q);
    }
    csv << '\n';
    if (options.progress) options.progress(i + 1, options.frames);
  }
  summary.ticks = rig.tick();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  csv.commit();

  nlohmann::ordered_json m;
  m["format"] = "eyehand-dump";
  m["format_version"] = 1;
  m["eyehand_version"] = options.version;
  m["rig_name"] = rig.config().name;
  m["rig_file"] = options.rig_arg;
  m["rig_file_fnv1a64"] = options.rig_arg.empty() ? std::string() : rig_file_hash(options.rig_arg);
  m["seed"] = rig.config().seed;
  m["tick_seconds"] = rig.tick_seconds();
  m["every"] = options.every;
  if (rig.has_stereo()) {  // left/ and right/
    const StereoSpec& spec = rig.stereo().spec();
    m["image"] = {{"width", spec.width}, {"height", spec.height}, {"type", "png, 8-bit BGR"}};
    m["intrinsics"] = {{"fx", spec.fx}, {"fy", spec.fy}, {"cx", spec.cx}, {"cy", spec.cy}};
    m["baseline_m"] = spec.baseline_m;
  }
  nlohmann::ordered_json cameras = nlohmann::ordered_json::object();  // cameras/NAME/
  for (const auto& name : monos) {
    const CameraSpec& spec = rig.camera(name).spec();
    cameras[name] = {{"width", spec.width}, {"height", spec.height}, {"fx", spec.fx}, {"fy", spec.fy}, {"cx", spec.cx}, {"cy", spec.cy}};
  }
  m["cameras"] = cameras;
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const auto& c : columns) joints.push_back(c);
  m["joints"] = joints;
  const auto info = nlohmann::json::parse(rig.backend_info_json(), nullptr, false);
  m["backend_info"] = info.is_discarded() ? nlohmann::json::object() : info;
  nlohmann::json renderer = nullptr;
  if (info.is_object()) {
    for (const auto& [name, b] : info.items()) {
      if (b.is_object() && b.contains("render")) renderer = b["render"];
    }
  }
  m["renderer"] = renderer;
  m["frames_requested"] = summary.frames_requested;
  m["frames"] = summary.frames_written;
  m["frames_missing"] = summary.frames_missing;
  m["ended_early"] = summary.ended_early;
  m["failed_steps"] = summary.failed_steps;
  // Last: written after every image and the CSV are in place; true only for a dump that
  // holds every frame asked for, so that a short one is never taken for a whole one.
  m["complete"] = summary.whole();
  sync_file_system(out);  // the images, written without a sync each
  write_file_atomic(out / "manifest.json", m.dump(2) + "\n");
  return summary;
}

}  // namespace eyehand::protocols
