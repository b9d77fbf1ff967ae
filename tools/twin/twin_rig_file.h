// The digital twin's rig file: the simulated rig it serves, with the simulated
// components moved to the hardware backends (ptu, dynamixel, opencv) at the twin's
// device paths, relative paths made absolute and no `record:` (the twin's own rig
// records there). Everything else (name, seed, tick, tolerances, the model, the base
// pose) is the source's.
#pragma once

#include "rig/rig_config.h"

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::twin {

struct TwinJoint {
  std::string name;
  int id = 0;               // Dynamixel servo ID (unused on the PTU)
  double gear_ratio = 1.0;  // servo radians per joint unit
  bool prismatic = false;
  double max_velocity = 0;  // rad/s or m/s, 0: the device's
};

struct TwinGroup {
  std::string name;
  bool ptu = false;  // else Dynamixel
  std::vector<TwinJoint> joints;
};

struct TwinRigFile {
  rig::RigConfig source;
  std::filesystem::path ptu_port, dynamixel_port;  // empty: no such device
  unsigned ptu_baud = 115200, dynamixel_baud = 1000000;
  std::vector<TwinGroup> groups;
  std::string camera;  // the stereo component's name
  std::string stream;  // what FFmpeg opens (unix:/path/stereo.sock)
  std::filesystem::path stamps, calibration;
  std::string ffmpeg_options;
};

// Writes the rig file (atomically). Throws std::runtime_error naming the file.
void write_twin_rig_file(const TwinRigFile& twin, const std::filesystem::path& file);

}  // namespace eyehand::twin
