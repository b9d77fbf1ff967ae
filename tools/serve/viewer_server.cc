#include "tools/serve/viewer_server.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace eyehand::serve {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rig::Status;
using rig::StatusCode;

constexpr const char* kBoundary = "eyehandframe";
// A stream with nothing new sends something this often, so that a page that went away is
// noticed (its write fails) and its thread freed.
constexpr std::chrono::milliseconds kHeartbeat{1000};

void require_file(const fs::path& file, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error("viewer: " + what + " not found: " + file.string());
}

void answer(httplib::Response& res, const Status& s) {
  json j = {{"status", s ? "ok" : rig::status_code_name(s.code())}};
  if (!s) j["message"] = s.message();
  res.status = s ? 200 : 409;
  res.set_content(j.dump(), "application/json");
}

void bad_request(httplib::Response& res, const std::string& why) {
  res.status = 400;
  res.set_content(json{{"status", "bad_request"}, {"message", why}}.dump(), "application/json");
}

// The request's JSON object, or "" and a 400 naming what is wrong. An empty body is {}.
bool read_body(const httplib::Request& req, httplib::Response& res, json& body) {
  if (req.body.empty()) {
    body = json::object();
    return true;
  }
  try {
    body = json::parse(req.body);
  } catch (const json::parse_error& e) {
    bad_request(res, std::string("the body of ") + req.path + " is not JSON: " + e.what());
    return false;
  }
  if (!body.is_object()) {
    bad_request(res, std::string("the body of ") + req.path + " must be a JSON object");
    return false;
  }
  return true;
}

bool field(const json& body, const char* name, json::value_t type, const httplib::Request& req,
           httplib::Response& res) {
  const auto it = body.find(name);
  const bool number = type == json::value_t::number_float;
  if (it == body.end() || (number ? !it->is_number() : it->type() != type)) {
    bad_request(res, req.path + ": field '" + name + "' is missing or not " +
                         (number ? "a number" : type == json::value_t::string ? "a string" : "a boolean"));
    return false;
  }
  return true;
}

}  // namespace

fs::path default_page_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "eyehand" / "serve";
    if (fs::is_regular_file(installed / "index.html", ec)) return installed.lexically_normal();
  }
  return EYEHAND_SERVE_PAGE_DIR;
}

void ServerOptions::validate() const {
  if (host.empty()) throw std::invalid_argument("viewer: ServerOptions.host is empty");
  if (port < 0 || port > 65535) throw std::invalid_argument("viewer: ServerOptions.port = " + std::to_string(port) + " is not a TCP port (0..65535)");
  if (max_streams < 1 || max_streams > 1000) {
    throw std::invalid_argument("viewer: ServerOptions.max_streams = " + std::to_string(max_streams) + " is not in 1..1000");
  }
}

class ViewerServer::Impl {
 public:
  httplib::Server http;
  ViewerScene scene;
};

ViewerServer::ViewerServer(ViewerScene scene, LiveFeed& feed, ViewerControl& control, ServerOptions options)
    : impl_(std::make_unique<Impl>()), feed_(feed), host_(options.host) {
  options.validate();
  require_file(options.page_dir / "index.html", "the viewer's page");
  require_file(options.page_dir / "viewer.js", "the viewer's script");
  require_file(options.three_dir / "build" / "three.min.js", "three.js (Debian package libjs-three)");
  require_file(options.three_dir / "examples" / "js" / "controls" / "OrbitControls.js",
               "three.js's OrbitControls (Debian package libjs-three)");
  impl_->scene = std::move(scene);
  httplib::Server& http = impl_->http;
  const int streams = options.max_streams;
  http.new_task_queue = [streams] { return new httplib::ThreadPool(static_cast<std::size_t>(streams) + 8); };
  // One request per connection, and short waits for a request that does not come: no
  // connection outlives its request by more than a second, so stop() closes them all.
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second viewer on
  // a port in use listens beside the first instead of being told it is taken.
  http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  http.set_keep_alive_max_count(1);
  http.set_keep_alive_timeout(1);
  http.set_read_timeout(1, 0);
  http.set_write_timeout(2, 0);
  http.set_payload_max_length(64 * 1024);  // the page's requests are a few dozen bytes
  // Nothing is compressed: Debian's httplib brotli-compresses every text response a browser
  // accepts so, which costs seconds of CPU for three.js on each page load, to save bytes that
  // travel over localhost or an SSH tunnel. The request is httplib's own, non-const object,
  // handed to this hook by reference before its response is encoded.
  http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response&) {
    const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  http.set_mount_point("/three", options.three_dir.string());
  http.set_mount_point("/", options.page_dir.string(), {{"Cache-Control", "no-cache"}});
  http.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    res.status = 500;
    res.set_content(json{{"status", "error"}, {"message", req.path + ": " + what}}.dump(), "application/json");
  });

  http.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(impl_->scene.json, "application/json");
  });
  http.Get(R"(/api/mesh/(\d+))", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    const unsigned long index = id.size() > 9 ? impl_->scene.meshes.size() : std::stoul(id);
    if (index >= impl_->scene.meshes.size()) {
      res.status = 404;
      res.set_content(json{{"status", "not_found"}, {"message", "no mesh " + id + " (the scene has " +
                                                                      std::to_string(impl_->scene.meshes.size()) + ")"}}.dump(),
                      "application/json");
      return;
    }
    res.set_content(impl_->scene.meshes[index], "application/octet-stream");
  });
  http.Get(R"(/api/texture/(\d+))", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    const unsigned long index = id.size() > 9 ? impl_->scene.textures.size() : std::stoul(id);
    if (index >= impl_->scene.textures.size()) {
      res.status = 404;
      res.set_content(json{{"status", "not_found"}, {"message", "no texture " + id}}.dump(), "application/json");
      return;
    }
    const ViewerScene::File& file = impl_->scene.textures[index];
    res.set_content(file.bytes, file.content_type.c_str());
  });
  http.Get("/api/snapshot", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(feed_.state(), "application/json");
  });

  // Each open stream counts until httplib releases its provider (the page left, or stop()).
  auto open_stream = [this, streams](httplib::Response& res) {
    if (open_streams_.fetch_add(1) >= streams) {
      open_streams_.fetch_sub(1);
      res.status = 503;
      res.set_content(json{{"status", "busy"}, {"message", "the viewer has " + std::to_string(streams) +
                                                               " streams open: close a page"}}.dump(),
                      "application/json");
      return false;
    }
    res.set_header("Cache-Control", "no-cache");
    return true;
  };
  auto close_stream = [this](bool) { open_streams_.fetch_sub(1); };

  http.Get("/api/state", [this, open_stream, close_stream](const httplib::Request&, httplib::Response& res) {
    if (!open_stream(res)) return;
    auto seen = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, seen](std::size_t, httplib::DataSink& sink) {
          std::string state;
          if (feed_.wait_state(*seen, state, kHeartbeat)) {
            const std::string event = "data: " + state + "\n\n";
            return sink.write(event.data(), event.size());
          }
          if (feed_.closed()) return false;
          static const std::string comment = ": waiting\n\n";  // an SSE comment, ignored by the page
          return sink.write(comment.data(), comment.size());
        },
        close_stream);
  });

  http.Get(R"(/stream/([^/]+)\.mjpg)", [this, open_stream, close_stream](const httplib::Request& req, httplib::Response& res) {
    const std::string camera = req.matches[1];
    const auto& names = impl_->scene.cameras;
    if (std::find(names.begin(), names.end(), camera) == names.end()) {
      res.status = 404;
      res.set_content(json{{"status", "not_found"}, {"message", "the rig has no camera '" + camera + "'"}}.dump(),
                      "application/json");
      return;
    }
    if (!open_stream(res)) return;
    struct Cursor {
      std::uint64_t seen = 0;
      std::shared_ptr<const FeedImage> last;
      bool started = false;
    };
    auto cursor = std::make_shared<Cursor>();
    res.set_chunked_content_provider(
        std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
        [this, camera, cursor](std::size_t, httplib::DataSink& sink) {
          if (!cursor->started) {
            cursor->started = true;
            const std::string first = std::string("--") + kBoundary + "\r\n";
            if (!sink.write(first.data(), first.size())) return false;
          }
          std::shared_ptr<const FeedImage> image;
          if (feed_.wait_image(camera, cursor->seen, image, kHeartbeat)) {
            cursor->last = image;
          } else if (feed_.closed()) {
            return false;
          } else if (!cursor->last) {
            return true;  // no image yet: wait on
          }
          // Each part ends with the next boundary, so that the browser shows the frame at
          // once rather than when the next one begins. A repeated frame is the heartbeat.
          std::string_view jpeg;
          try {
            jpeg = cursor->last->jpeg();
          } catch (const std::exception&) {
            return false;  // an image OpenCV cannot encode ends this stream, not the viewer
          }
          const std::string head = "Content-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg.size()) + "\r\n\r\n";
          const std::string tail = std::string("\r\n--") + kBoundary + "\r\n";
          return sink.write(head.data(), head.size()) && sink.write(jpeg.data(), jpeg.size()) &&
                 sink.write(tail.data(), tail.size());
        },
        close_stream);
  });

  http.Post("/api/command", [&control](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, body)) return;
    if (!field(body, "group", json::value_t::string, req, res) || !field(body, "joint", json::value_t::string, req, res) ||
        !field(body, "position", json::value_t::number_float, req, res)) {
      return;
    }
    const double position = body["position"].get<double>();
    answer(res, control.command_joint(body["group"], body["joint"], position));
  });
  http.Post("/api/stop", [&control](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, body)) return;
    std::string reason = "the viewer's stop button";
    if (body.contains("reason")) {
      if (!field(body, "reason", json::value_t::string, req, res)) return;
      reason = body["reason"];
    }
    answer(res, control.emergency_stop(reason));
  });
  http.Post("/api/resume", [&control](const httplib::Request&, httplib::Response& res) { answer(res, control.resume()); });
  http.Post("/api/play", [&control](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, body) || !field(body, "playing", json::value_t::boolean, req, res)) return;
    answer(res, control.play(body["playing"].get<bool>()));
  });
  http.Post("/api/seek", [&control](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, body)) return;
    const auto tick = body.find("tick");
    if (tick == body.end() || !tick->is_number_unsigned()) {
      bad_request(res, req.path + ": field 'tick' is missing or not a whole number >= 0");
      return;
    }
    answer(res, control.seek(tick->get<std::uint64_t>()));
  });

  port_ = options.port == 0 ? http.bind_to_any_port(options.host) : (http.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port_ <= 0) {
    throw std::runtime_error("viewer: cannot listen on " + options.host + ":" + std::to_string(options.port) +
                             " (in use? another port: --port)");
  }
  thread_ = std::thread([this] {
    impl_->http.listen_after_bind();
    listened_ = true;
  });
}

ViewerServer::~ViewerServer() { stop(); }

std::string ViewerServer::url() const { return "http://" + host_ + ":" + std::to_string(port_) + "/"; }

void ViewerServer::stop() {
  feed_.close();
  // stop() before the listening thread has entered its loop is lost: wait until it runs.
  while (thread_.joinable() && !listened_ && !impl_->http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  impl_->http.stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace eyehand::serve
