// JointGroup's checks of what a backend returns, and read_at's interpolation, on a
// group whose samples are scripted: positions linear in time, so the state at any
// instant between two samples is known in closed form.
#include "rig/joint_group.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace eyehand::rig {
namespace {

class ScriptedGroup : public JointGroup {
 public:
  ScriptedGroup() : JointGroup("scripted") {}
  std::int64_t t_ns = 0;
  std::uint64_t seq = 0;
  double bad_value = 0.0;     // != 0: returned as the second joint's velocity
  std::size_t sizes = 2;      // position vector size returned

 protected:
  void do_configure() override {
    JointGroupSpec s;
    s.joints = {{"a", JointKind::kRevolute, -10, 10, 1, 0}, {"b", JointKind::kRevolute, -10, 10, 1, 0}};
    set_spec(s);
  }
  Status do_read(JointGroupState& st) override {
    st.position = {1e-9 * static_cast<double>(t_ns), -2e-9 * static_cast<double>(t_ns)};  // 1 rad/s and -2 rad/s
    st.position.resize(sizes);
    st.velocity = {1.0, bad_value != 0.0 ? bad_value : -2.0};
    st.stamp = {t_ns, ClockDomain::kHostSteady, seq, ""};
    return Status::ok();
  }
  Status do_write(const std::vector<double>&) override { return Status::ok(); }
};

TEST(JointHistory, StateBetweenTwoSamplesIsInterpolatedAndStampedThere) {
  ScriptedGroup g;
  g.configure();
  JointGroupState s;
  for (int k = 0; k < 3; ++k) {
    g.t_ns = k * 10'000'000;
    g.seq = k + 1;
    ASSERT_TRUE(g.read(s));
  }
  ASSERT_TRUE(g.read_at({15'000'000, ClockDomain::kHostSteady, 0, ""}, s));
  EXPECT_EQ(s.stamp.time_ns, 15'000'000);
  EXPECT_EQ(s.stamp.sequence, 3u);
  EXPECT_NEAR(s.position[0], 0.015, 1e-12);
  EXPECT_NEAR(s.position[1], -0.030, 1e-12);
  // On a sample: that sample, exactly.
  ASSERT_TRUE(g.read_at({10'000'000, ClockDomain::kHostSteady, 0, ""}, s));
  EXPECT_EQ(s.position[0], 0.01);
  EXPECT_EQ(s.stamp.sequence, 2u);
  // After the newest: the newest with its own stamp (the caller sees the gap).
  ASSERT_TRUE(g.read_at({25'000'000, ClockDomain::kHostSteady, 0, ""}, s));
  EXPECT_EQ(s.stamp.time_ns, 20'000'000);
  // Another clock: nothing to interpolate on.
  ASSERT_TRUE(g.read_at({15'000'000, ClockDomain::kSimulation, 0, ""}, s));
  EXPECT_EQ(s.stamp.time_ns, 20'000'000);
}

TEST(JointHistory, NonFiniteOutputIsADeviceErrorNamingTheJoint) {
  ScriptedGroup g;
  g.configure();
  g.bad_value = std::numeric_limits<double>::quiet_NaN();
  JointGroupState s;
  const Status r = g.read(s);
  EXPECT_EQ(r.code(), StatusCode::kDeviceError);
  EXPECT_NE(r.message().find("joint 'b'"), std::string::npos) << r;
  EXPECT_NE(r.message().find("velocities"), std::string::npos) << r;
}

TEST(JointHistory, WrongSizedOutputIsADeviceError) {
  ScriptedGroup g;
  g.configure();
  g.sizes = 1;
  JointGroupState s;
  const Status r = g.read(s);
  EXPECT_EQ(r.code(), StatusCode::kDeviceError);
  EXPECT_NE(r.message().find("1 positions for 2 joints"), std::string::npos) << r;
}

}  // namespace
}  // namespace eyehand::rig
