#include "tools/sweep/point_run.h"

#include "model/input_file.h"
#include "model/core/atomic_file.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string os_error(const std::string& what, const fs::path& p) {
  return what + " " + p.string() + ": " + std::strerror(errno);
}

fs::path points_dir(const fs::path& dir) { return dir / "points"; }

// flock on DIR/points/<id>.lock: held while a process runs the point, released by the
// kernel when that process dies (kill -9 included). -1 when someone else holds it.
int try_lock(const fs::path& dir, const std::string& id) {
  const fs::path file = points_dir(dir) / (id + ".lock");
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(os_error("cannot open lock", file));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return -1;
    errno = err;
    throw std::runtime_error(os_error("cannot lock", file));
  }
  return fd;
}

std::string hostname() {
  char buf[256] = {};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

// The last few non-empty lines of the log: the child's own error message.
std::string log_tail(const fs::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) {
    const auto cr = line.rfind('\r');  // progress bars redraw with \r: keep the last state
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) all.push_back(line);
  }
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += (out.empty() ? "" : " | ") + all[i];
  return out;
}

std::string config_yaml(const ExperimentSpec& e, const Point& p, const std::vector<std::string>& argv) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "id" << YAML::Value << p.id;
  y << YAML::Key << "experiment" << YAML::Value << e.name;
  y << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : p.settings) y << YAML::Key << k << YAML::Value << v.text;
  y << YAML::EndMap;
  y << YAML::Key << "seed" << YAML::Value << p.seed;
  y << YAML::Key << "rig" << YAML::Value << p.rig;
  y << YAML::Key << "argv" << YAML::Value << YAML::Flow << argv;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

void write_status(const fs::path& folder, const PointStatus& s) {
  nlohmann::ordered_json j;
  j["status"] = s.done ? "done" : "failed";
  j["exit_status"] = s.exit_status;
  j["signal"] = s.signal;
  j["error"] = s.error;
  j["wall_s"] = s.wall_s;
  j["host"] = s.host;
  eyehand::write_file_atomic(folder / "status.json", j.dump(2) + "\n");
}

}  // namespace

const char* state_name(PointState s) {
  switch (s) {
    case PointState::pending: return "pending";
    case PointState::partial: return "partial";
    case PointState::claimed: return "running";
    case PointState::done: return "done";
    case PointState::failed: return "failed";
  }
  return "?";
}

PointState point_state(const fs::path& dir, const std::string& id) {
  std::error_code ec;
  if (fs::exists(points_dir(dir) / id / "status.json", ec))
    return read_point_status(dir, id).done ? PointState::done : PointState::failed;
  if (fs::exists(points_dir(dir) / (id + ".lock"), ec)) {
    const int fd = try_lock(dir, id);
    if (fd < 0) return PointState::claimed;
    ::close(fd);
  }
  return fs::exists(points_dir(dir) / (id + ".partial"), ec) ? PointState::partial : PointState::pending;
}

PointStatus read_point_status(const fs::path& dir, const std::string& id) {
  const fs::path file = points_dir(dir) / id / "status.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error(file.string() + ": cannot open");
  return parse_point_status(model::read_input_file(file, model::InputKind::kManifest), file.string());
}

PointStatus parse_point_status(const std::string& text, const std::string& label) {
  try {
    const auto j = nlohmann::json::parse(text);
    PointStatus s;
    const std::string status = j.at("status").get<std::string>();
    if (status != "done" && status != "failed") throw std::runtime_error("status is '" + status + "', not done or failed");
    s.done = status == "done";
    for (const auto& [key, field] : {std::pair{"exit_status", &s.exit_status}, std::pair{"signal", &s.signal}}) {
      // Checked before get<int>: nlohmann would cast 1e300 into an int, which C++ leaves undefined.
      const auto& v = j.at(key);
      if (!v.is_number_integer() || v.get<std::int64_t>() < -1'000'000 || v.get<std::int64_t>() > 1'000'000)
        throw std::runtime_error(std::string(key) + " is not a small integer");
      *field = static_cast<int>(v.get<std::int64_t>());
    }
    s.error = j.at("error").get<std::string>();
    s.wall_s = j.at("wall_s").get<double>();
    s.host = j.at("host").get<std::string>();
    return s;
  } catch (const std::exception& e) {
    throw std::runtime_error(label + ": " + e.what());
  }
}

PointRun::PointRun(const fs::path& dir, const ExperimentSpec& experiment, const Point& point, int lock_fd)
    : dir_(dir),
      partial_(points_dir(dir) / (point.id + ".partial")),
      final_(points_dir(dir) / point.id),
      experiment_(experiment),
      point_(point),
      lock_fd_(lock_fd) {}

std::unique_ptr<PointRun> PointRun::start(const fs::path& dir, const ExperimentSpec& experiment, const Point& point,
                                          const fs::path& program) {
  fs::create_directories(points_dir(dir));
  const int fd = try_lock(dir, point.id);
  if (fd < 0) return nullptr;
  std::unique_ptr<PointRun> run(new PointRun(dir, experiment, point, fd));
  // Whatever a killed run left behind is redone from nothing.
  fs::remove_all(run->partial_);
  fs::create_directories(run->partial_);
  const std::vector<std::string> args = point_arguments(experiment, point, run->partial_ / "run");
  run->argv_ = {program.string()};
  run->argv_.insert(run->argv_.end(), args.begin(), args.end());
  std::vector<std::string> recorded = run->argv_;  // the file's path, not /proc/self/exe
  std::error_code ec;
  if (program == "/proc/self/exe") recorded[0] = fs::read_symlink(program, ec).string();
  eyehand::write_file_atomic(run->partial_ / "config.yaml", config_yaml(experiment, point, recorded));
  const fs::path log = run->log();
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error(os_error("cannot create", log));
  ::close(log_fd);
  run->start_s_ = now_s();
  return run;
}

PointStatus PointRun::finish(int exit_status, int signal) {
  PointStatus s;
  s.wall_s = now_s() - start_s_;
  s.host = hostname();
  s.exit_status = signal ? -1 : exit_status;
  s.signal = signal;
  nlohmann::json metrics = nlohmann::json::object();
  if (s.exit_status == 0) {
    if (!experiment_.metrics_file.empty()) {
      const fs::path file = partial_ / "run" / experiment_.metrics_file;
      std::ifstream in(file);
      try {
        if (!in) throw std::runtime_error("missing");
        metrics = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        s.error = "the subcommand exited 0 but its metrics file " + file.string() + " is unreadable: " + e.what();
      }
    }
    s.done = s.error.empty();
  } else {
    const std::string how = s.signal ? "killed by signal " + std::to_string(s.signal) + " (" + strsignal(s.signal) + ")"
                                     : "exit status " + std::to_string(s.exit_status);
    s.error = how + ": " + log_tail(partial_ / "log.txt", 3);
  }
  eyehand::write_file_atomic(partial_ / "metrics.json", metrics.dump(2) + "\n");
  write_status(partial_, s);
  // A stale complete folder (a failed point being retried) gives way to the new one.
  fs::remove_all(final_);
  eyehand::publish_folder(partial_, final_);  // synced: a done point survives a power loss as done
  ::close(lock_fd_);
  lock_fd_ = -1;
  return s;
}

PointRun::~PointRun() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace eyehand::sweep
