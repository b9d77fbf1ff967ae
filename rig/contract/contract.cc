#include "rig/contract/contract.h"

#include "model/robot_model.h"
#include "rig/backends/common/tick_pacer.h"
#include "rig/rig.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig::contract {

namespace {

constexpr double kTwoPi = 2 * M_PI;

// A failed check: what was seen, thrown to end the check.
struct Failure {
  std::string detail;
};
[[noreturn]] void fail(const std::string& detail) { throw Failure{detail}; }

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The time a stamp should be compared with, on its own clock; nothing for a device's clock.
std::optional<std::int64_t> now_on(const SampleStamp& stamp, Rig& rig) {
  if (stamp.domain == ClockDomain::kSimulation) {
    if (!rig.clock()) fail("a sample stamped on a simulated clock, on a rig that has none: stamp with BackendContext::clock");
    return rig.clock()->now_ns();
  }
  if (stamp.domain == ClockDomain::kHostSteady)
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return std::nullopt;
}

class Checker {
 public:
  Checker(const RigConfig& config, const ContractOptions& options) : config_(config), options_(options) {}

  ContractReport run() {
    ContractReport report;
    const std::pair<const char*, std::function<std::string()>> checks[] = {
        {"configure", [&] { return check_configure(); }},   {"spec", [&] { return check_spec(); }},
        {"activation", [&] { return check_activation(); }}, {"read", [&] { return check_read(); }},
        {"stamps", [&] { return check_stamps(); }},         {"follows", [&] { return check_follows(); }},
        {"fresh_samples", [&] { return check_fresh(); }},   {"lifecycle", [&] { return check_lifecycle(); }},
        {"camera", [&] { return check_camera(); }},         {"target", [&] { return check_target(); }},
    };
    for (const auto& [name, check] : checks) {
      CheckResult result{name, Outcome::kPass, ""};
      try {
        result.detail = check();
        if (result.detail.rfind("skipped: ", 0) == 0) result.outcome = Outcome::kSkip;
      } catch (const Failure& f) {
        result.outcome = Outcome::kFail;
        result.detail = f.detail;
      } catch (const std::exception& e) {
        result.outcome = Outcome::kFail;
        result.detail = std::string("threw: ") + e.what();
      }
      report.checks.push_back(std::move(result));
    }
    return report;
  }

 private:
  std::unique_ptr<Rig> open(bool activate) {
    auto rig = std::make_unique<Rig>(config_);
    rig->configure();
    if (activate) rig->activate();
    return rig;
  }
  JointGroup& mover(Rig& rig) const {
    if (rig.joint_group_names().empty()) fail("the rig has no joint group");
    return rig.joint_group(options_.moving_group.empty() ? rig.joint_group_names().front() : options_.moving_group);
  }
  double tick() const { return config_.tick_seconds; }
  // The largest lag a stamp may show behind the tick it is read at, and the lead, s.
  double max_lag() const { return options_.latency_s + options_.clock_offset_s + tick() + 1e-3; }
  double max_lead() const { return options_.clock_offset_s + 1e-3; }
  void step(Rig& rig, const char* what) {
    if (Status s = rig.step(); !s) fail(std::string(what) + ": step: " + s.to_string());
  }
  // A stamp against the tick it is read at ("" when it is within the declared latency).
  std::string stamp_problem(const SampleStamp& stamp, Rig& rig, const std::string& owner) {
    const auto now = now_on(stamp, rig);
    if (!now) return "";
    const double lag = static_cast<double>(*now - stamp.time_ns) * 1e-9;
    if (lag > max_lag())
      return owner + ": a sample stamped " + number(lag) + " s before the tick it was read at (" + clock_name(stamp) +
             "); the declared latency allows " + number(options_.latency_s) + " s";
    if (-lag > max_lead())
      return owner + ": a sample stamped " + number(-lag) + " s after the tick it was read at (" + clock_name(stamp) + ")";
    return "";
  }

  std::string check_configure() {
    auto rig = open(false);
    std::string groups;
    for (const auto& name : rig->joint_group_names())
      groups += (groups.empty() ? "" : ", ") + name + " (" + std::to_string(rig->joint_group(name).spec().size()) + ")";
    return "joint groups " + (groups.empty() ? std::string("none") : groups) + (rig->has_stereo() ? ", a stereo camera" : "");
  }

  std::string check_spec() {
    auto rig = open(false);
    std::shared_ptr<const model::RobotModel> robot;
    if (!config_.model.empty()) robot = rig->model();
    std::size_t joints = 0;
    for (const auto& name : rig->joint_group_names()) {
      std::set<std::string> seen;
      for (const JointSpec& j : rig->joint_group(name).spec().joints) {
        ++joints;
        const std::string where = "group '" + name + "' joint '" + j.name + "'";
        if (!seen.insert(j.name).second) fail(where + " appears twice");
        if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.lower < j.upper))
          fail(where + ": limits [" + number(j.lower) + ", " + number(j.upper) + "] are not an interval");
        if (j.kind == JointKind::kRevolute && (j.lower < -kTwoPi - 1e-9 || j.upper > kTwoPi + 1e-9))
          fail(where + ": limits [" + number(j.lower) + ", " + number(j.upper) +
               "] rad go past a full turn: degrees given as radians?");
        if (!robot) continue;
        if (!robot->has_joint(j.name)) fail(where + ": the model '" + config_.model.string() + "' has no such joint");
        const model::Joint& m = robot->joints[robot->joint_index(j.name)];
        if ((std::isfinite(m.lower) && j.lower < m.lower - 1e-6) || (std::isfinite(m.upper) && j.upper > m.upper + 1e-6))
          fail(where + ": limits [" + number(j.lower) + ", " + number(j.upper) + "] are wider than the URDF's [" +
               number(m.lower) + ", " + number(m.upper) + "]");
      }
    }
    return std::to_string(joints) + " joints, limits in radians" + (robot ? " and within the URDF's" : "");
  }

  std::string check_activation() {
    auto rig = open(false);
    const std::vector<std::string> names = rig->joint_group_names();
    std::vector<JointGroupState> before(names.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
      Status s = rig->joint_group(names[i]).read(before[i]);
      if (!s && options_.drop_rate > 0) s = rig->joint_group(names[i]).read(before[i]);  // one dropped read
      if (!s) fail("group '" + names[i] + "' read while inactive: " + s.to_string());
    }
    rig->activate();
    for (std::size_t i = 0; i < before.size(); ++i) {
      const std::string& name = names[i];
      JointGroupState after;
      // A device that may drop reads gets a few ticks to bring one.
      Status s;
      for (int t = 0; t < (options_.drop_rate > 0 ? 4 : 1); ++t) {
        step(*rig, "after activate");
        if ((s = rig->joint_group(name).read(after))) break;
      }
      if (!s) fail("group '" + name + "' read after activate: " + s.to_string());
      for (std::size_t k = 0; k < after.position.size(); ++k) {
        if (std::abs(after.position[k] - before[i].position[k]) > 2e-3)
          fail("group '" + name + "' joint '" + rig->joint_group(name).spec().joints[k].name + "' moved from " +
               number(before[i].position[k]) + " to " + number(after.position[k]) + " on activation: it must hold where it is");
      }
    }
    return "every joint held its position";
  }

  std::string check_read() {
    auto rig = open(true);
    long reads = 0, drops = 0;
    std::string last_drop;
    std::map<std::string, std::uint64_t> sequences;
    for (int t = 0; t < options_.ticks; ++t) {
      step(*rig, "tick");
      for (const auto& name : rig->joint_group_names()) {
        JointGroupState state;
        const Status s = rig->joint_group(name).read(state);
        ++reads;
        if (s.code() == StatusCode::kNoData || s.code() == StatusCode::kStale) {
          ++drops;
          last_drop = "group '" + name + "': " + s.to_string();
        } else if (!s) {
          fail("group '" + name + "' read at tick " + std::to_string(t + 1) + ": " + s.to_string());
        } else if (const auto it = sequences.find(name); it != sequences.end() && it->second == state.stamp.sequence) {
          ++drops;  // ok, but the sample of the tick before: no new sample either
          last_drop = "group '" + name + "': sequence " + std::to_string(state.stamp.sequence) + " again";
        }
        if (s) sequences[name] = state.stamp.sequence;
      }
    }
    if (static_cast<double>(drops) > options_.drop_rate * static_cast<double>(reads))
      fail(std::to_string(drops) + " of " + std::to_string(reads) + " reads brought no new sample (the last: " + last_drop +
           "); the declared drop rate is " + number(options_.drop_rate));
    return std::to_string(reads) + " reads, " + std::to_string(drops) + " without a new sample";
  }

  std::string check_stamps() {
    auto rig = open(true);
    std::map<std::string, SampleStamp> last;
    std::map<std::string, std::pair<double, double>> device_offsets;  // per group: min, max of host - stamp
    for (int t = 0; t < options_.ticks; ++t) {
      step(*rig, "tick");
      for (const auto& name : rig->joint_group_names()) {
        JointGroupState state;
        if (!rig->joint_group(name).read(state)) continue;
        const SampleStamp& stamp = state.stamp;
        if (const auto it = last.find(name); it != last.end() && same_clock(it->second, stamp) && stamp.time_ns < it->second.time_ns)
          fail("group '" + name + "': a stamp went back in time, from " + number(it->second.seconds()) + " to " + number(stamp.seconds()) + " s");
        last[name] = stamp;
        if (const std::string problem = stamp_problem(stamp, *rig, "group '" + name + "'"); !problem.empty()) fail(problem);
        if (stamp.domain == ClockDomain::kDevice) {
          const auto host = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
          const double offset = static_cast<double>(host - stamp.time_ns) * 1e-9;
          auto [it, fresh] = device_offsets.emplace(name, std::make_pair(offset, offset));
          it->second = {std::min(it->second.first, offset), std::max(it->second.second, offset)};
        }
      }
    }
    for (const auto& [name, range] : device_offsets) {
      if (range.second - range.first > max_lag() + max_lead())
        fail("group '" + name + "': its device clock drifted " + number(range.second - range.first) +
             " s against the host's over the run; the declared latency and clock offset allow " + number(max_lag() + max_lead()));
    }
    return "stamps within " + number(options_.latency_s) + " s latency of the tick they are read at";
  }

  // One commanded move of the moving group's first joint, read every tick.
  struct Move {
    std::string group, joint;
    double start = 0, goal = 0;
    SampleStamp commanded_at;  // on the group's clock
    bool commanded_at_known = false;
    std::vector<JointGroupState> samples;
    std::vector<Status> statuses;
  };
  Move run_move() {
    auto rig = open(true);
    JointGroup& g = mover(*rig);
    Move m;
    m.group = g.name();
    m.joint = g.spec().joints.at(0).name;
    JointGroupState start;
    if (const Status s = g.read(start); !s) fail("group '" + m.group + "' read: " + s.to_string());
    const JointSpec& j = g.spec().joints[0];
    const double delta = std::min(0.2, 0.25 * (j.upper - j.lower));
    const double dir = j.upper - start.position[0] >= start.position[0] - j.lower ? 1.0 : -1.0;
    m.start = start.position[0];
    m.goal = m.start + dir * delta;
    std::vector<double> q = g.last_command();
    q[0] = m.goal;
    // A rig on the host's clock runs in real time, as a control loop would: a device's lag
    // shows in time only then.
    std::optional<device::TickPacer> pacer;
    if (!rig->clock()) pacer.emplace(tick());
    if (pacer) pacer->wait();
    if (const auto now = now_on(start.stamp, *rig)) {
      m.commanded_at = start.stamp;
      m.commanded_at.time_ns = *now;
      m.commanded_at_known = true;
    }
    if (const Status s = g.write(JointCommand::position(q)); !s) fail("group '" + m.group + "' write: " + s.to_string());
    for (int t = 0; t < std::max(options_.ticks, 25); ++t) {
      if (pacer) pacer->wait();
      step(*rig, "tick");
      JointGroupState state;
      m.statuses.push_back(g.read(state));
      m.samples.push_back(state);
    }
    return m;
  }
  const Move& move() {
    if (!move_) move_ = run_move();
    return *move_;
  }

  std::string check_follows() {
    const Move& m = move();
    const double delta = m.goal - m.start;
    std::optional<double> answered_s;
    double end = m.start;
    for (std::size_t t = 0; t < m.samples.size(); ++t) {
      const Status& s = m.statuses[t];
      if (s.code() == StatusCode::kNoData || s.code() == StatusCode::kStale) continue;
      if (!s) fail("group '" + m.group + "' read: " + s.to_string());
      const double p = m.samples[t].position[0];
      end = p;
      if (!answered_s && (p - m.start) / delta > 0.05 && m.commanded_at_known && same_clock(m.samples[t].stamp, m.commanded_at))
        answered_s = static_cast<double>(m.samples[t].stamp.time_ns - m.commanded_at.time_ns) * 1e-9;
    }
    const std::string joint = "group '" + m.group + "' joint '" + m.joint + "'";
    if ((end - m.start) / delta < -0.05)
      fail(joint + " moved away from the command: from " + number(m.start) + " towards " + number(m.goal) + ", it ended at " + number(end));
    if (std::abs(end - m.goal) > std::max(0.1 * std::abs(delta), 0.01))
      fail(joint + " commanded from " + number(m.start) + " to " + number(m.goal) + " rad ended at " + number(end) + " after " +
           std::to_string(m.samples.size()) + " ticks");
    const double allowed = options_.latency_s + 3 * tick() + 1e-3;
    if (answered_s && *answered_s > allowed)
      fail(joint + " answered the command " + number(*answered_s) + " s after it by its own stamps, more than the declared latency (" +
           number(options_.latency_s) + " s) and three ticks: samples stamped when read that are older, or declare the latency");
    return joint + " reached the command" + (answered_s ? ", answering " + number(*answered_s) + " s after it" : std::string());
  }

  std::string check_fresh() {
    const Move& m = move();
    for (std::size_t t = 1; t < m.samples.size(); ++t) {
      if (!m.statuses[t] || !m.statuses[t - 1]) continue;
      const JointGroupState &a = m.samples[t - 1], &b = m.samples[t];
      // Moving: the samples on either side differ (a device at rest, or one whose latency has
      // not brought the motion yet, repeats its data legitimately).
      const bool moving = t >= 2 && t + 1 < m.samples.size() && m.statuses[t - 2] && m.statuses[t + 1] &&
                          m.samples[t - 2].position != a.position && m.samples[t + 1].position != b.position;
      if (moving && b.stamp.sequence != a.stamp.sequence && b.position == a.position && b.velocity == a.velocity)
        fail("group '" + m.group + "': sample " + std::to_string(b.stamp.sequence) + " repeats the data of sample " +
             std::to_string(a.stamp.sequence) + " while the joint moves: a repeated sample keeps its sequence number");
      if (b.stamp.sequence == a.stamp.sequence && (b.position != a.position || b.stamp.time_ns != a.stamp.time_ns))
        fail("group '" + m.group + "': new data came with the sequence number " + std::to_string(b.stamp.sequence) +
             " of the sample before: a reader takes it for a repeat");
    }
    return "every new sequence number brought new data while moving";
  }

  std::string check_lifecycle() {
    auto rig = open(false);
    for (int round = 0; round < 2; ++round) {
      if (round > 0) rig->configure();
      rig->activate();
      for (int t = 0; t < 4; ++t) step(*rig, "tick");
      rig->deactivate();
      if (const Status s = rig->step(); s.code() != StatusCode::kNotActive) fail("an inactive rig stepped: " + s.to_string());
      JointGroup& g = mover(*rig);
      if (const Status s = g.write(JointCommand::position(g.last_command())); s.code() != StatusCode::kNotActive)
        fail("group '" + g.name() + "' took a command while inactive: " + s.to_string());
      rig->cleanup();
    }
    return "configured, activated, stepped, deactivated and cleaned up twice";
  }

  std::string check_camera() {
    if (!options_.camera) return "skipped: no camera declared";
    auto rig = open(true);
    if (!rig->has_stereo()) fail("the rig has no stereo camera (declare none: --no-camera)");
    long reads = 0, drops = 0;
    bool eyes_differ = false, not_blank = false;
    std::uint64_t last_sequence = 0;
    bool have_last = false;
    for (int t = 0; t < std::min(options_.ticks, 8); ++t) {
      step(*rig, "tick");
      StereoFrame frame;
      const Status s = rig->stereo().read(frame);
      ++reads;
      if (s.code() == StatusCode::kNoData || s.code() == StatusCode::kStale) {
        ++drops;
        continue;
      }
      if (!s) fail("stereo read at tick " + std::to_string(t + 1) + ": " + s.to_string());
      if (have_last && frame.stamp.sequence <= last_sequence)
        fail("a new frame's sequence " + std::to_string(frame.stamp.sequence) + " does not follow " + std::to_string(last_sequence));
      last_sequence = frame.stamp.sequence;
      have_last = true;
      if (const std::string problem = stamp_problem(frame.stamp, *rig, "stereo camera"); !problem.empty()) fail(problem);
      double lo = 0, hi = 0;
      cv::minMaxLoc(frame.left.reshape(1), &lo, &hi);
      not_blank |= hi - lo > 10;
      eyes_differ |= cv::norm(frame.left, frame.right, cv::NORM_L1) > 0;
    }
    if (static_cast<double>(drops) > options_.drop_rate * static_cast<double>(reads))
      fail(std::to_string(drops) + " of " + std::to_string(reads) + " frames did not come; the declared drop rate is " + number(options_.drop_rate));
    if (!not_blank) fail("every frame is flat (no contrast)");
    if (!eyes_differ) fail("the left and right images are identical in every frame");
    return std::to_string(reads - drops) + " frames of the spec's size, on time, with two different eyes";
  }

  std::string check_target() {
    if (!options_.target || !options_.camera) return "skipped: no target declared";
    auto rig = open(true);
    if (!rig->has_stereo() || !rig->target_placer() || !rig->ground_truth()) return "skipped: the rig places no target (a simulator's)";
    step(*rig, "tick");
    Eigen::Isometry3d eye;
    if (const Status s = rig->ground_truth()->link_pose(rig->ground_truth()->left_camera_frame(), eye); !s)
      fail("ground truth of the left eye: " + s.to_string());
    if (const Status s = rig->target_placer()->place(eye * Eigen::Vector3d(0, 0, 0.5)); !s) fail("place: " + s.to_string());
    StereoFrame frame;
    if (const Status s = rig->stereo().read(frame); !s) fail("stereo read: " + s.to_string());
    const StereoSpec& spec = rig->stereo().spec();
    const cv::Vec3b centre = frame.left.at<cv::Vec3b>(static_cast<int>(spec.cy), static_cast<int>(spec.cx));
    if (!(centre[0] > 150 && centre[2] < 120))
      fail("a target 0.5 m ahead of the left eye is not blue at its image centre (BGR " + std::to_string(centre[0]) + ", " +
           std::to_string(centre[1]) + ", " + std::to_string(centre[2]) + ")");
    return "the placed target shows in the same tick's frame";
  }

  const RigConfig& config_;
  const ContractOptions& options_;
  std::optional<Move> move_;
};

}  // namespace

void ContractOptions::validate() const {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("contract options: " + what);
  };
  check(std::isfinite(latency_s) && latency_s >= 0 && latency_s <= 60, "latency_s = " + number(latency_s) + " must be in [0, 60] s");
  check(drop_rate >= 0 && drop_rate <= 1, "drop_rate = " + number(drop_rate) + " must be in [0, 1]");
  check(std::isfinite(clock_offset_s) && clock_offset_s >= 0 && clock_offset_s <= 3600,
        "clock_offset_s = " + number(clock_offset_s) + " must be in [0, 3600] s");
  check(ticks >= 5 && ticks <= 10000, "ticks = " + std::to_string(ticks) + " must be in [5, 10000]");
}

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kPass: return "PASS";
    case Outcome::kFail: return "FAIL";
    case Outcome::kSkip: return "SKIP";
  }
  return "?";
}

bool ContractReport::passed() const {
  return std::none_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.outcome == Outcome::kFail; });
}

const CheckResult* ContractReport::find(const std::string& name) const {
  for (const CheckResult& c : checks)
    if (c.name == name) return &c;
  return nullptr;
}

std::string ContractReport::text() const {
  std::string out;
  int failed = 0, skipped = 0;
  for (const CheckResult& c : checks) {
    out += std::string(outcome_name(c.outcome)) + "  " + c.name + ": " + c.detail + "\n";
    failed += c.outcome == Outcome::kFail;
    skipped += c.outcome == Outcome::kSkip;
  }
  out += std::to_string(checks.size() - failed - skipped) + " passed, " + std::to_string(failed) + " failed, " +
         std::to_string(skipped) + " skipped\n";
  return out;
}

std::vector<std::string> check_names() {
  return {"configure", "spec", "activation", "read", "stamps", "follows", "fresh_samples", "lifecycle", "camera", "target"};
}

ContractReport run_contract(const RigConfig& config, const ContractOptions& options) {
  options.validate();
  return Checker(config, options).run();
}

}  // namespace eyehand::rig::contract
