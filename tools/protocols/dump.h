// Image dumps: drive a rig through a scripted motion and write what its cameras see
// (format in docs/your-own-robot.md, "Image dumps"). `eyehand dump` is a thin wrapper around run_dump.
#pragma once

#include "rig/rig.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace eyehand::protocols {

struct DumpOptions {
  std::filesystem::path out_dir;  // created; must be absent or empty
  int frames = 100;               // frames written
  int every = 1;                  // one frame every `every` ticks
  std::string rig_arg;            // what --rig named (file or recording folder), for the manifest
  std::string version = "";       // eyehand version, for the manifest
  std::function<void(int done, int total)> progress;  // optional, after each frame

  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

struct DumpSummary {
  int frames_requested = 0;  // DumpOptions::frames
  int frames_written = 0;   // frames with images
  int frames_missing = 0;   // ticks whose observation had no frame (dropped, ...)
  std::uint64_t ticks = 0;  // rig ticks stepped
  double seconds = 0.0;     // wall time of the loop
  std::vector<std::string> problems;  // non-ok statuses seen, "tick N: ..."
  bool ended_early = false;  // a replay ran out of data (kEndOfStream)
  int failed_steps = 0;      // rig.step() calls that returned an error (a device fault, a missed deadline)

  // Every frame asked for was written and the rig never failed: what the manifest's
  // "complete" says and `eyehand dump` exits 0 on.
  bool whole() const { return frames_written == frames_requested && !ended_early && failed_steps == 0; }
};

// The scripted motion, one command per joint group for `tick` (rad / m): smooth
// sinusoids on the arm's first four joints around where they were at activation,
// within limits; the head fixates the hand LED when the rig has ground truth
// ("hand_led" and "camera_optical_frame"), else sweeps slowly. `home` holds each
// group's position at activation.
void write_scripted_motion(rig::Rig& rig, std::uint64_t tick,
                           const std::vector<std::pair<std::string, std::vector<double>>>& home);

// Activates the rig when needed, runs the loop, writes the dump; its manifest says
// "complete": true only when the summary is whole(). Throws
// std::runtime_error for an output folder that cannot be written, the rig's
// configure errors; statuses in the loop are collected in the summary.
DumpSummary run_dump(rig::Rig& rig, const DumpOptions& options);

// FNV-1a 64 of a file's bytes (of manifest.json for a recording folder) as 16 hex digits.
std::string rig_file_hash(const std::filesystem::path& rig_arg);

}  // namespace eyehand::protocols
