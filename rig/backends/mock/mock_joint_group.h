// A mock joint group: position targets reach the state through first-order
// dynamics x' = (target - x) / time_constant, measured once per tick with optional
// latency, noise, freezing and failure.
#pragma once

#include "rig/backend.h"
#include "rig/backends/mock/mock_faults.h"
#include "rig/backends/mock/mock_world.h"

#include <deque>
#include <random>

namespace eyehand::rig::mock {

class MockJointGroup : public JointGroup {
 public:
  // Reads the section (joints, lower, upper, initial, time_constant, faults).
  // Throws ConfigError.
  MockJointGroup(const ComponentContext& ctx, MockWorld& world, double tick_seconds);
  ~MockJointGroup() override;

  // One tick of dynamics and one measurement; called by the backend.
  void advance();

 protected:
  void do_configure() override;
  void do_cleanup() override;
  Status do_read(JointGroupState& state) override;
  Status do_write(const std::vector<double>& targets) override;

 private:
  Status fault_status() const;
  void measure();
  void publish();

  MockWorld& world_;
  double tick_seconds_;
  std::uint64_t seed_;
  JointGroupSpec spec_;
  std::vector<double> initial_;
  double time_constant_ = 0.05;  // s
  FaultOptions faults_;

  std::mt19937_64 rng_;
  std::vector<double> position_, velocity_, target_;
  std::deque<JointGroupState> history_;  // newest at the back
  std::uint64_t sequence_ = 0;
  std::uint64_t ticks_ = 0;
};

}  // namespace eyehand::rig::mock
