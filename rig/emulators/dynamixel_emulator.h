// An emulated chain of Dynamixel X-series servos (Protocol 2.0): each servo has the
// control table of rig/backends/dynamixel/dynamixel_protocol.h, moves to its goal
// position with its profile velocity and acceleration (trapezoidal, as the servo's
// own profile) only while torque is enabled, and answers PING, READ, WRITE, SYNC
// READ, SYNC WRITE and REBOOT. An alert sets an overload in the hardware error
// status and bit 7 of every status packet's error byte until a reboot.
#pragma once

#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "rig/emulators/device_model.h"
#include "rig/emulators/serial_emulator.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace eyehand::rig::emulators {

struct DynamixelServoConfig {
  std::uint8_t id = 1;
  std::uint16_t model_number = 1020;  // XM430-W350
  std::uint8_t firmware = 45;
  std::int32_t initial_position = 2048;  // counts
  std::int32_t min_position = 0, max_position = 4095;
  std::uint32_t velocity_limit = 200;  // 0.229 rev/min units (~4.8 rad/s)
};

class DynamixelModel : public DeviceModel {
 public:
  explicit DynamixelModel(std::vector<DynamixelServoConfig> servos);
  std::string receive(std::string_view bytes, double now_s) override;
  void advance(double now_s) override;
  std::string power_up(double now_s) override;
  std::string alert(double now_s) override;

  // The true position of servo `id` in counts; throws std::out_of_range for an unknown id.
  double position_counts(std::uint8_t id) const;
  bool torque_enabled(std::uint8_t id) const;

  // Driven by something else (the digital twin's physics): from the first call on, the
  // servos stop following their own profile. Servo `id` was at `position` counts moving
  // at `velocity` counts/s at `at_s` (steady clock, s); until the next call its present
  // position is that motion carried on (at most 0.1 s on). Throws std::out_of_range for
  // an unknown id.
  void drive(std::uint8_t id, double position, double velocity, double at_s);
  // The goal position the host wrote, counts.
  std::int32_t goal_position(std::uint8_t id) const;
  // True while the servo would move: torque on and no hardware error latched.
  bool holding(std::uint8_t id) const;

 private:
  struct Servo {
    DynamixelServoConfig config;
    std::array<std::uint8_t, 256> table{};
    double position = 0, velocity = 0;  // counts, counts/s
    std::uint8_t alert_bits = 0;
    double driven_position = 0, driven_velocity = 0, driven_at_s = 0;  // the driver's last sample
  };
  void reset(Servo& s);
  void sync_table(Servo& s);
  Servo* find(std::uint8_t id);
  const Servo* find(std::uint8_t id) const;
  std::string handle(const std::vector<std::uint8_t>& params, std::uint8_t id, std::uint8_t instruction);
  std::string status_bytes(const Servo& s, std::uint8_t error, const std::uint8_t* data, std::size_t n) const;

  std::vector<Servo> servos_;
  dynamixel::PacketReader reader_;  // keeps a partial packet between reads
  double last_s_ = -1;
  bool driven_ = false;
};

std::unique_ptr<SerialEmulator> make_dynamixel_emulator(const std::vector<DynamixelServoConfig>& servos,
                                                        const EmulatorOptions& options);

}  // namespace eyehand::rig::emulators
