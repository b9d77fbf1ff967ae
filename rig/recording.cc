#include "rig/recording.h"

#include "model/core/number_text.h"
#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/rig_config.h"

#include "model/input_file.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cinttypes>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <locale>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace eyehand::rig {

namespace {

using ordered_json = nlohmann::ordered_json;

// A rigid transform as 12 numbers, row-major 3x4 [R | t] (17 digits: exact).
ordered_json pose_json(const Eigen::Isometry3d& pose) {
  ordered_json v = ordered_json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) v.push_back(pose.matrix()(r, c));
  return v;
}

// Throws std::invalid_argument naming `what` unless it is 12 numbers of a rigid transform.
Eigen::Isometry3d pose_from_json(const nlohmann::json& j, const std::string& what) {
  const auto v = j.get<std::vector<double>>();
  if (v.size() != 12) throw std::invalid_argument(what + " has " + std::to_string(v.size()) + " numbers, expected 12");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  if (!pose.matrix().allFinite() ||
      !(pose.linear().transpose() * pose.linear()).isApprox(Eigen::Matrix3d::Identity(), 1e-9))
    throw std::invalid_argument(what + " is not a finite rigid transform");
  return pose;
}

// Messages go into one CSV cell: no separators, quotes or line breaks.
std::string cell(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (c == ',') c = ';';
    else if (c == '\n' || c == '\r') c = ' ';
    else if (c == '"') c = '\'';
  }
  return out;
}

std::string frame_name(std::uint64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06" PRIu64 ".png", index);
  return buf;
}

std::string stamp_cells(std::uint64_t index, std::uint64_t tick, const SampleStamp& s, const Status& st) {
  std::ostringstream o;
  o.imbue(std::locale::classic());  // integers, whatever locale the host set: "1000", not "1.000"
  // A device clock is written "device:NAME" (check_stamp keeps commas out of NAME).
  o << index << ',' << tick << ',' << s.time_ns << ',' << clock_domain_name(s.domain)
    << (s.domain == ClockDomain::kDevice ? ":" + s.device : std::string()) << ',' << s.sequence << ','
    << status_code_name(st.code()) << ',' << cell(st.message());
  return o.str();
}

// JSON has no infinity (nlohmann writes null): a continuous joint's open limits are
// written as null and read back as -inf / +inf.
ordered_json limit_json(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

double limit_from_json(const nlohmann::json& v, double open) { return v.is_null() ? open : v.get<double>(); }

ordered_json spec_json(const JointGroupSpec& spec) {
  ordered_json joints = ordered_json::array();
  for (const auto& j : spec.joints) {
    joints.push_back({{"name", j.name},
                      {"kind", j.kind == JointKind::kPrismatic ? "prismatic" : "revolute"},
                      {"lower", limit_json(j.lower)},
                      {"upper", limit_json(j.upper)},
                      {"max_velocity", j.max_velocity},
                      {"max_effort", j.max_effort}});
  }
  return joints;
}

// A name that becomes part of a file name in the recording folder (joints_<group>.csv).
bool plain_file_name_part(const std::string& name) {
  return !name.empty() && name.find_first_of("/\\") == std::string::npos && name.find('\0') == std::string::npos &&
         name != "." && name != "..";
}

JointGroupSpec spec_from_json(const nlohmann::json& joints, const std::string& group) {
  if (!joints.is_array()) throw std::invalid_argument("joint group '" + group + "': joints is not a list");
  JointGroupSpec spec;
  for (const auto& j : joints) {
    JointSpec s;
    s.name = j.at("name").get<std::string>();
    const std::string where = "joint group '" + group + "', joint '" + s.name + "': ";
    const std::string kind = j.at("kind").get<std::string>();
    if (kind != "prismatic" && kind != "revolute") throw std::invalid_argument(where + "unknown kind '" + kind + "'");
    s.kind = kind == "prismatic" ? JointKind::kPrismatic : JointKind::kRevolute;
    s.lower = limit_from_json(j.at("lower"), -std::numeric_limits<double>::infinity());
    s.upper = limit_from_json(j.at("upper"), std::numeric_limits<double>::infinity());
    if (!(s.lower <= s.upper)) throw std::invalid_argument(where + "lower " + exact_number(s.lower) + " > upper " + exact_number(s.upper));
    s.max_velocity = j.value("max_velocity", 0.0);
    s.max_effort = j.value("max_effort", 0.0);
    if (!(s.max_velocity >= 0) || !(s.max_effort >= 0)) throw std::invalid_argument(where + "negative max_velocity or max_effort");
    for (const auto& other : spec.joints) {
      if (other.name == s.name) throw std::invalid_argument(where + "appears twice");
    }
    spec.joints.push_back(std::move(s));
  }
  return spec;
}

// An integer field in [lo, hi]; JSON numbers may be written as floats, and a float past
// int's range must not reach a conversion.
int int_in_range(const nlohmann::json& v, const char* field, int lo, int hi) {
  const double d = v.get<double>();
  if (!(d >= lo && d <= hi) || d != std::floor(d)) {
    throw std::invalid_argument(std::string(field) + " = " + v.dump() + " is not an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return static_cast<int>(d);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(line);
  while (std::getline(ss, item, ',')) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Full-match number parsing: the whole cell must be the number ("1.5garbage", " 1",
// "" are errors, not 1.5, 1 or 0), and doubles must be finite. Throws
// std::invalid_argument naming the column and the cell; the caller adds file:line.
template <typename T>
T parse_cell(const std::string& text, const char* column) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    throw std::invalid_argument(std::string(column) + ": expected " +
                                (std::is_floating_point_v<T> ? "a number" : std::is_signed_v<T> ? "an integer" : "a non-negative integer") +
                                ", got '" + text + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) throw std::invalid_argument(std::string(column) + ": expected a finite number, got '" + text + "'");
  }
  return value;
}

constexpr const char* kStampHeader = "index,tick,time_ns,domain,sequence,status,message";

// The header of a group's CSV: the stamp columns, then each joint's position, velocity
// and effort, named by the joint.
std::string joint_rows_header(const JointGroupSpec& spec) {
  std::string header = kStampHeader;
  for (const char* prefix : {"pos_", "vel_", "eff_"}) {
    for (const auto& j : spec.joints) {
      header += ',';
      header += prefix;
      header += j.name;
    }
  }
  return header;
}

}  // namespace

Recorder::Recorder(const std::filesystem::path& dir, RecordingLayout layout, const std::string& rig_yaml)
    : dir_(dir), layout_(std::move(layout)) {
  std::error_code ec;
  if (std::filesystem::exists(dir_) && !std::filesystem::is_empty(dir_, ec)) {
    throw std::runtime_error("recording folder '" + dir_.string() + "' exists and is not empty: choose a new one");
  }
  std::filesystem::create_directories(dir_ / "left", ec);
  std::filesystem::create_directories(dir_ / "right", ec);
  if (ec) throw std::runtime_error("cannot create recording folder '" + dir_.string() + "': " + ec.message());
  write_file_atomic(dir_ / "rig.yaml", rig_yaml);
  write_manifest(false);
  csv("frames.csv", kStampHeader);
  for (const auto& [name, spec] : layout_.groups) {
    csv("joints_" + name + ".csv", joint_rows_header(spec));
    std::string cmd_header = "tick";
    for (const auto& j : spec.joints) cmd_header += "," + j.name;
    csv("commands_" + name + ".csv", cmd_header);
  }
}

// Never finishes: a recorder destroyed unfinished belongs to a run that stopped
// early, and its recording stays incomplete (CSVs partial, manifest without
// "complete": true) so that replay refuses it.
Recorder::~Recorder() = default;

Recorder::Csv& Recorder::csv(const std::string& file, const std::string& header) {
  auto it = csv_.find(file);
  if (it != csv_.end()) return it->second;
  Csv& c = csv_[file];
  c.final_path = dir_ / file;
  c.partial_path = dir_ / ("." + file + ".partial");
  c.out.open(c.partial_path, std::ios::binary | std::ios::trunc);
  if (!c.out) throw std::runtime_error("cannot write '" + c.partial_path.string() + "': " + std::strerror(errno));
  // Integers through a stream follow std::locale::global ("1.000" in de_DE): the file's
  // numbers are the classic locale's whatever the host program chose.
  c.out.imbue(std::locale::classic());
  c.out << header << '\n';
  check_written(c);
  return c;
}

// A full disk or a lost device is found at the row that failed, not at finish() hours
// later; the rows before it stay in the partial file.
void Recorder::check_written(Csv& c) {
  c.out.flush();
  if (!c.out) throw std::runtime_error("cannot write '" + c.partial_path.string() + "': the recording stops here");
}

void Recorder::record(const Observation& obs) {
  if (finished_) throw std::logic_error("recording '" + dir_.string() + "' is finished");
  const std::uint64_t index = count_++;
  if (!layout_.camera.empty()) {
    const bool has_pixels = obs.has_frame && !obs.frame.left.empty();
    if (has_pixels) {
      std::vector<unsigned char> png;
      for (const auto& [sub, img] : {std::pair{"left", &obs.frame.left}, std::pair{"right", &obs.frame.right}}) {
        if (!encode_image(".png", *img, png)) throw std::runtime_error("cannot encode a PNG for '" + dir_.string() + "'");
        // Synced all at once by finish(), before the manifest says the recording is complete.
        write_file_atomic(dir_ / sub / frame_name(index), png.data(), png.size(), Durability::kLater);
      }
      ++frames_;
    }
    // A frame-less row keeps its status (a dropped frame replays as a dropped frame).
    Csv& f = csv_.at("frames.csv");
    f.out << stamp_cells(index, obs.tick, obs.frame.stamp, has_pixels ? obs.frame_status
                                                                        : (obs.frame_status.is_ok() ? Status(StatusCode::kNoData, "no frame recorded") : obs.frame_status))
          << '\n';
  }
  for (const auto& g : obs.joints) {
    Csv& c = csv_.at("joints_" + g.name + ".csv");
    c.out << stamp_cells(index, obs.tick, g.state.stamp, g.status);
    for (const auto* v : {&g.state.position, &g.state.velocity, &g.state.effort}) {
      for (double x : *v) c.out << ',' << exact_number(x);
    }
    c.out << '\n';
  }
  for (auto& [name, c] : csv_) check_written(c);
}

void Recorder::record_commands(std::uint64_t tick, const std::string& group, const std::vector<double>& command) {
  auto it = csv_.find("commands_" + group + ".csv");
  if (it == csv_.end() || command.empty()) return;
  it->second.out << tick;
  for (double x : command) it->second.out << ',' << exact_number(x);
  it->second.out << '\n';
  check_written(it->second);
}

void Recorder::finish() {
  if (finished_) return;
  finished_ = true;
  for (auto& [name, c] : csv_) {
    c.out.close();
    if (!c.out) throw std::runtime_error("cannot write '" + c.partial_path.string() + "'");
  }
  sync_file_system(dir_);  // the frames, written without a sync each
  for (auto& [name, c] : csv_) publish_file(c.partial_path, c.final_path);
  write_manifest(true);
}

void Recorder::write_manifest(bool complete) {
  ordered_json m;
  m["format"] = kRecordingFormat;
  m["format_version"] = kRecordingFormatVersion;
  m["rig_name"] = layout_.rig_name;
  m["rig_file"] = "rig.yaml";
  m["seed"] = layout_.seed;
  m["tick_seconds"] = layout_.tick_seconds;
  m["model"] = layout_.model.string();
  if (!layout_.model_base.isApprox(Eigen::Isometry3d::Identity(), 0.0)) m["model_base"] = pose_json(layout_.model_base);
  for (const auto& [joint, origin] : layout_.model_fixed_joints) m["model_fixed_joints"][joint] = pose_json(origin);
  if (!layout_.model_attachments.empty()) {
    ordered_json parts = ordered_json::array();  // in order: a part may hang from an earlier one
    for (const auto& a : layout_.model_attachments)
      parts.push_back({{"name", a.name}, {"model", std::filesystem::absolute(a.urdf).string()}, {"parent", a.parent},
                       {"pose", pose_json(a.parent_T_root)}});
    m["model_attachments"] = parts;
  }
  if (!layout_.model_package_path.empty()) {
    ordered_json roots = ordered_json::array();
    for (const auto& dir : layout_.model_package_path) roots.push_back(std::filesystem::absolute(dir).string());
    m["model_package_path"] = roots;
  }
  ordered_json groups = ordered_json::array();
  for (const auto& [name, spec] : layout_.groups) groups.push_back({{"name", name}, {"joints", spec_json(spec)}});
  m["joint_groups"] = groups;
  if (layout_.stereo) {
    const StereoSpec& s = *layout_.stereo;
    m["stereo"] = {{"name", layout_.camera}, {"width", s.width}, {"height", s.height}, {"fx", s.fx}, {"fy", s.fy},
                   {"cx", s.cx}, {"cy", s.cy}, {"baseline", s.baseline_m}};
  }
  m["backend_info"] = ordered_json::parse(layout_.backend_info_json, nullptr, false);
  if (m["backend_info"].is_discarded()) m["backend_info"] = ordered_json::object();
  m["observations"] = count_;
  m["frames"] = frames_;
  m["complete"] = complete;  // last: a manifest that says true was written after everything else
  write_file_atomic(dir_ / "manifest.json", m.dump(2) + "\n");
}

bool recording_is_complete(const std::filesystem::path& dir) {
  std::string text;
  try {
    text = model::read_input_file(dir / "manifest.json", model::InputKind::kManifest);
  } catch (const model::InputError&) {
    return false;
  }
  const nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
  if (m.is_discarded() || !m.is_object()) return false;
  const auto complete = m.find("complete");
  return complete != m.end() && *complete == true;  // a comparison: a non-boolean is "not complete", not a throw
}

namespace {

std::string read_text(const std::filesystem::path& file, model::InputKind kind, const std::string& what_if_missing) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw std::runtime_error(what_if_missing);
  return model::read_input_file(file, kind);
}

// Walks the data rows of a recording CSV (`extra` columns after the seven stamp columns),
// checking each and handing it to `on_row`; errors name `label` and the line. The header
// must be `header` when that is given: columns are read by position, so a file of
// another group or another joint order would otherwise be read as this one.
template <typename OnRow>
void parse_rows(const std::string& csv, const std::string& label, std::size_t extra, OnRow&& on_row,
                const std::string& header = "") {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!header.empty() && line != header) {
    throw std::runtime_error(label + ":1: the header is '" + model::quote_for_message(line) + "', expected '" +
                             model::quote_for_message(header) + "'");
  }
  int lineno = 1;
  std::optional<std::uint64_t> previous_tick;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::string where = label + ":" + std::to_string(lineno) + ": ";
    const auto cells = split(line);
    if (cells.size() != 7 + extra) {
      throw std::runtime_error(where + "expected " + std::to_string(7 + extra) + " columns, got " +
                               std::to_string(cells.size()));
    }
    try {
      RecordedSample s;
      s.index = parse_cell<std::uint64_t>(cells[0], "index");
      s.tick = parse_cell<std::uint64_t>(cells[1], "tick");
      s.stamp.time_ns = parse_cell<std::int64_t>(cells[2], "time_ns");
      const auto colon = cells[3].find(':');
      s.stamp.domain = clock_domain_from_name(cells[3].substr(0, colon));
      if (colon != std::string::npos) {
        if (s.stamp.domain != ClockDomain::kDevice) throw std::invalid_argument("domain: only a device clock names a device");
        s.stamp.device = cells[3].substr(colon + 1);
      }
      s.stamp.sequence = parse_cell<std::uint64_t>(cells[4], "sequence");
      s.status = Status(status_code_from_name(cells[5]), cells[6]);
      // Replay walks the rows in order and waits for the next tick: a tick that
      // repeats or goes back would never be reached.
      if (previous_tick && s.tick <= *previous_tick) {
        throw std::invalid_argument("tick: " + std::to_string(s.tick) + " after tick " + std::to_string(*previous_tick) +
                                    ": ticks must increase strictly");
      }
      previous_tick = s.tick;
      on_row(s, cells);
    } catch (const std::logic_error& e) {
      throw std::runtime_error(where + e.what());
    }
  }
}

}  // namespace

RecordingLayout parse_recording_manifest(const std::string& json, const std::string& label) {
  const nlohmann::json m = nlohmann::json::parse(json, nullptr, false);
  if (m.is_discarded() || !m.is_object()) throw std::runtime_error("recording '" + label + "': manifest is not valid JSON");
  RecordingLayout layout;
  try {
    if (m.value("format", std::string()) != kRecordingFormat) {
      throw std::runtime_error("recording '" + label + "': format is not '" + kRecordingFormat + "'");
    }
    const nlohmann::json version = m.contains("format_version") ? m.at("format_version") : nlohmann::json(0);
    if (!version.is_number_integer() || version.get<std::int64_t>() != kRecordingFormatVersion) {
      throw std::runtime_error("recording '" + label + "': format_version " + version.dump() + ", this program reads " +
                               std::to_string(kRecordingFormatVersion));
    }
    if (const auto complete = m.find("complete"); complete == m.end() || *complete != true) {
      throw std::runtime_error("recording '" + label +
                               "' is incomplete (manifest.json lacks \"complete\": true): the recording process "
                               "stopped before finishing it; record it again");
    }
    layout.rig_name = m.value("rig_name", std::string());
    if (!m.at("seed").is_number_unsigned()) throw std::invalid_argument("seed = " + m.at("seed").dump() + " is not a non-negative integer");
    layout.seed = m.at("seed").get<std::uint64_t>();
    layout.tick_seconds = m.at("tick_seconds").get<double>();
    if (!(layout.tick_seconds > 0 && layout.tick_seconds <= kMaxTickSeconds)) {
      throw std::invalid_argument("tick_seconds = " + exact_number(layout.tick_seconds) + " is not in (0, 10]");
    }
    const auto& groups = m.at("joint_groups");
    if (!groups.is_array()) throw std::invalid_argument("joint_groups is not a list");
    for (const auto& g : groups) {
      const std::string name = g.at("name").get<std::string>();
      if (!plain_file_name_part(name)) throw std::invalid_argument("joint group name '" + name + "' cannot name a file");
      for (const auto& [other, spec] : layout.groups) {
        if (other == name) throw std::invalid_argument("joint group '" + name + "' appears twice");
      }
      layout.groups.emplace_back(name, spec_from_json(g.at("joints"), name));
    }
    if (m.contains("stereo")) {
      const auto& s = m.at("stereo");
      StereoSpec spec;
      spec.width = int_in_range(s.at("width"), "stereo.width", 1, kMaxImageSide);
      spec.height = int_in_range(s.at("height"), "stereo.height", 1, kMaxImageSide);
      spec.fx = s.at("fx").get<double>();
      spec.fy = s.at("fy").get<double>();
      spec.cx = s.at("cx").get<double>();
      spec.cy = s.at("cy").get<double>();
      spec.baseline_m = s.at("baseline").get<double>();
      spec.validate();
      layout.stereo = spec;
      layout.camera = s.at("name").get<std::string>();
      if (layout.camera.empty()) throw std::invalid_argument("stereo.name is empty");
    }
    if (m.contains("backend_info")) layout.backend_info_json = m.at("backend_info").dump();
    for (const auto& [key, count] : {std::pair{"observations", &layout.observations}, std::pair{"frames", &layout.frames}}) {
      if (!m.contains(key)) continue;
      if (!m.at(key).is_number_unsigned()) throw std::invalid_argument(std::string(key) + " = " + m.at(key).dump() + " is not a count");
      *count = m.at(key).get<std::uint64_t>();
    }
    // Recordings made before the model was recorded have none: kinematics then need --rig.
    if (m.contains("model")) layout.model = m.at("model").get<std::string>();
    if (m.contains("model_package_path")) {
      for (const auto& dir : m.at("model_package_path").get<std::vector<std::string>>()) {
        layout.model_package_path.emplace_back(dir);
      }
    }
    if (m.contains("model_attachments")) {
      for (const auto& part : m.at("model_attachments")) {
        model::Attachment a;
        a.name = part.at("name").get<std::string>();
        a.label = "recording '" + label + "': model_attachments." + a.name;
        a.urdf = part.at("model").get<std::string>();
        a.parent = part.at("parent").get<std::string>();
        a.parent_T_root = pose_from_json(part.at("pose"), "model_attachments." + a.name + ".pose");
        layout.model_attachments.push_back(std::move(a));
      }
    }
    if (m.contains("model_base")) layout.model_base = pose_from_json(m.at("model_base"), "model_base");
    if (m.contains("model_fixed_joints")) {
      for (const auto& [joint, pose] : m.at("model_fixed_joints").items())
        layout.model_fixed_joints.emplace_back(joint, pose_from_json(pose, "model_fixed_joints." + joint));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("recording '" + label + "': " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("recording '" + label + "': " + e.what());
  }
  return layout;
}

std::vector<RecordedSample> parse_frame_rows(const std::string& csv, const std::string& label) {
  std::vector<RecordedSample> rows;
  parse_rows(csv, label, 0, [&](RecordedSample& s, const auto&) { rows.push_back(s); }, kStampHeader);
  return rows;
}

std::vector<RecordedGroupSample> parse_joint_rows(const std::string& csv, const std::string& label, const JointGroupSpec& spec) {
  std::string header = csv.substr(0, csv.find('\n'));
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header != joint_rows_header(spec)) {
    throw std::runtime_error(label + ":1: the header is '" + model::quote_for_message(header) + "', expected '" +
                             model::quote_for_message(joint_rows_header(spec)) + "'");
  }
  return parse_joint_rows(csv, label, spec.size());
}

std::vector<RecordedGroupSample> parse_joint_rows(const std::string& csv, const std::string& label, std::size_t joints) {
  const std::size_t n = joints;
  std::vector<RecordedGroupSample> rows;
  parse_rows(csv, label, 3 * n, [&](RecordedSample& s, const std::vector<std::string>& cells) {
    RecordedGroupSample g;
    static_cast<RecordedSample&>(g) = s;
    g.state.stamp = s.stamp;
    g.state.position.resize(n);
    g.state.velocity.resize(n);
    g.state.effort.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      g.state.position[i] = parse_cell<double>(cells[7 + i], "position");
      g.state.velocity[i] = parse_cell<double>(cells[7 + n + i], "velocity");
      g.state.effort[i] = parse_cell<double>(cells[7 + 2 * n + i], "effort");
    }
    rows.push_back(std::move(g));
  });
  return rows;
}

RecordingReader::RecordingReader(const std::filesystem::path& dir) : dir_(dir) {
  const std::filesystem::path manifest = dir_ / "manifest.json";
  const std::string text = read_text(manifest, model::InputKind::kManifest,
                                     "recording '" + dir_.string() + "': no manifest.json (not a recording)");
  layout_ = parse_recording_manifest(text, manifest.string());
  auto read_csv = [&](const std::string& file) {
    return read_text(dir_ / file, model::InputKind::kCsv, "recording '" + dir_.string() + "': cannot read " + file);
  };
  // A file cut at a row boundary parses; only the manifest's count tells it is short.
  auto check_rows = [&](const std::string& file, std::size_t rows) {
    if (layout_.observations && rows != *layout_.observations) {
      throw std::runtime_error("recording '" + dir_.string() + "': " + file + " has " + std::to_string(rows) +
                               " rows, the manifest says " + std::to_string(*layout_.observations) + " observations");
    }
  };
  if (!layout_.camera.empty()) {
    frames_ = parse_frame_rows(read_csv("frames.csv"), (dir_ / "frames.csv").string());
    check_rows("frames.csv", frames_.size());
    if (layout_.frames) {
      std::uint64_t images = 0;
      std::error_code ec;
      for (auto it = std::filesystem::directory_iterator(dir_ / "left", ec); !ec && it != std::filesystem::directory_iterator();
           it.increment(ec)) {
        images += it->path().extension() == ".png";
      }
      if (images < *layout_.frames) {
        throw std::runtime_error("recording '" + dir_.string() + "': left/ holds " + std::to_string(images) +
                                 " images, the manifest says " + std::to_string(*layout_.frames) + " frames");
      }
    }
  }
  for (const auto& s : frames_) last_tick_ = std::max(last_tick_, s.tick);
  for (const auto& [name, spec] : layout_.groups) {
    const std::string file = "joints_" + name + ".csv";
    auto& rows = groups_[name];
    rows = parse_joint_rows(read_csv(file), (dir_ / file).string(), spec);
    check_rows(file, rows.size());
    for (const auto& s : rows) last_tick_ = std::max(last_tick_, s.tick);
  }
}

const std::vector<RecordedGroupSample>& RecordingReader::group(const std::string& name) const {
  auto it = groups_.find(name);
  if (it == groups_.end()) throw std::out_of_range("recording '" + dir_.string() + "' has no joint group '" + name + "'");
  return it->second;
}

void RecordingReader::load_frame(std::uint64_t index, StereoFrame& frame) const {
  const auto left = dir_ / "left" / frame_name(index);
  const auto right = dir_ / "right" / frame_name(index);
  // Checked first: imread would block on a FIFO and read a device whole.
  for (const auto* file : {&left, &right}) model::check_input_file(*file, model::InputKind::kImage);
  frame.left = read_image(left, cv::IMREAD_COLOR);
  frame.right = read_image(right, cv::IMREAD_COLOR);
  if (frame.left.empty()) throw std::runtime_error("recording: cannot read '" + left.string() + "'");
  if (frame.right.empty()) throw std::runtime_error("recording: cannot read '" + right.string() + "'");
}

}  // namespace eyehand::rig
