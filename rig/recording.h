// The recording folder format, written by Recorder and read by the replay backend.
//
//   DIR/manifest.json          what was recorded; "complete": true is its last entry,
//                              written only after every other file is in place
//   DIR/rig.yaml               the rig description that was recorded
//   DIR/frames.csv             index,tick,time_ns,domain,sequence,status,message
//   DIR/joints_<group>.csv     index,tick,time_ns,domain,sequence,status,message,
//                              pos_<joint>...,vel_<joint>...,eff_<joint>...
//   DIR/commands_<group>.csv   tick,<joint>... : the command in force at each step
//   DIR/left/NNNNNN.png, DIR/right/NNNNNN.png   frame of observation NNNNNN (lossless)
//
// Every file is written under a temporary name and renamed; the CSVs grow as
// ".<name>.partial" and are renamed at the end. Numbers are printed in the shortest
// form that reads back exactly, in the classic locale whatever the host set.
#pragma once

#include "model/attachment.h"
#include "rig/joint_group.h"
#include "rig/observation.h"
#include "rig/stereo_camera.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::rig {

inline constexpr const char* kRecordingFormat = "eyehand-recording";
inline constexpr int kRecordingFormatVersion = 1;

// What a recording says about the rig it came from.
struct RecordingLayout {
  std::string rig_name;
  std::uint64_t seed = 1;
  double tick_seconds = 0.040;
  std::vector<std::pair<std::string, JointGroupSpec>> groups;  // in rig order
  std::string camera;                   // "" when none
  std::optional<StereoSpec> stereo;
  std::string backend_info_json = "{}";
  std::filesystem::path model;  // the rig's URDF (absolute), "" when it named none
  std::vector<model::Attachment> model_attachments;              // the rig's attach:
  Eigen::Isometry3d model_base = Eigen::Isometry3d::Identity();  // the rig's base: pose
  std::vector<std::pair<std::string, Eigen::Isometry3d>> model_fixed_joints;  // the rig's fixed_joints:
  std::vector<std::filesystem::path> model_package_path;          // the rig's package_path
  // What a finished recording's manifest counts: rows of each CSV (one per observation)
  // and frames with images; a reader checks the files against them.
  std::optional<std::uint64_t> observations, frames;
};

class Recorder {
 public:
  // Creates `dir` (it must be absent or empty) and writes an incomplete manifest.
  // Throws std::runtime_error naming the folder.
  Recorder(const std::filesystem::path& dir, RecordingLayout layout, const std::string& rig_yaml);
  // Does not finish: only finish() marks a recording complete. An unfinished one
  // (the run stopped early) stays incomplete, and replay refuses it.
  ~Recorder();

  // Appends one observation. Throws std::runtime_error naming the file when a write
  // fails (a full disk): at that row, with the rows before it kept.
  void record(const Observation& obs);
  // Appends the commands in force after step `tick`.
  void record_commands(std::uint64_t tick, const std::string& group, const std::vector<double>& command);
  // Renames the CSVs into place, then writes the manifest with "complete": true last.
  void finish();
  const std::filesystem::path& dir() const { return dir_; }
  std::uint64_t observations() const { return count_; }

 private:
  void write_manifest(bool complete);

  std::filesystem::path dir_;
  RecordingLayout layout_;
  std::uint64_t count_ = 0;
  std::uint64_t frames_ = 0;
  bool finished_ = false;
  struct Csv {
    std::filesystem::path final_path, partial_path;
    std::ofstream out;
  };
  std::map<std::string, Csv> csv_;
  Csv& csv(const std::string& file, const std::string& header);
  // Throws std::runtime_error naming the file when a write to it has failed.
  void check_written(Csv& c);
};

// One recorded observation (frames loaded on demand).
struct RecordedSample {
  std::uint64_t index = 0;
  std::uint64_t tick = 0;
  SampleStamp stamp;
  Status status;
};

struct RecordedGroupSample : RecordedSample {
  JointGroupState state;
};

// A complete recording, read into memory (frames stay on disk until asked for).
class RecordingReader {
 public:
  // Throws std::runtime_error naming the folder and file: missing or incomplete
  // manifest ("complete": true absent: the recording was interrupted), wrong format,
  // a CSV whose header is not the expected one or whose row count differs from the
  // manifest's observations (a file cut at a row boundary), fewer left images than the
  // manifest's frames, a malformed CSV row (file and line), a file that is not a regular
  // file or is above its kind's size limit (model/input_file.h).
  explicit RecordingReader(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  const RecordingLayout& layout() const { return layout_; }
  // Samples in recording order; at most one per tick.
  const std::vector<RecordedSample>& frames() const { return frames_; }
  const std::vector<RecordedGroupSample>& group(const std::string& name) const;
  // Loads the images of frame sample `index`. Throws std::runtime_error naming the file.
  void load_frame(std::uint64_t index, StereoFrame& frame) const;
  // The largest tick recorded.
  std::uint64_t last_tick() const { return last_tick_; }

 private:
  std::filesystem::path dir_;
  RecordingLayout layout_;
  std::vector<RecordedSample> frames_;
  std::map<std::string, std::vector<RecordedGroupSample>> groups_;
  std::uint64_t last_tick_ = 0;
};

// The parsers RecordingReader runs on the files' text; `label` (the file) starts every
// message. Each throws std::runtime_error naming the label (and line, for CSV rows): a
// manifest that is not JSON, of another format or version, incomplete, or with a field
// missing, mistyped or out of range (a group name that cannot name a file, a joint of
// unknown kind or with lower > upper, a camera size outside 1..kMaxImageSide); a CSV row
// with the wrong column count, a cell that is not entirely a number, a non-finite value,
// an unknown status or clock domain, or a tick that does not increase.
RecordingLayout parse_recording_manifest(const std::string& json, const std::string& label);
std::vector<RecordedSample> parse_frame_rows(const std::string& csv, const std::string& label);
std::vector<RecordedGroupSample> parse_joint_rows(const std::string& csv, const std::string& label, std::size_t joints);
// The same, the header checked against the group's joint names too.
std::vector<RecordedGroupSample> parse_joint_rows(const std::string& csv, const std::string& label, const JointGroupSpec& spec);

// Reads "complete" from DIR/manifest.json: true only for a finished recording.
bool recording_is_complete(const std::filesystem::path& dir);

}  // namespace eyehand::rig
