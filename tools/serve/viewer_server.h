// The viewer's HTTP side (cpp-httplib): the page and Debian's three.js as files, the scene
// and meshes, the state as server-sent events, every camera as an MJPEG stream, and the
// page's requests (joint commands, stop, playback) handed to a ViewerControl.
//
//   GET  /                     the page (tools/serve/page/)
//   GET  /three/...            three.js r111 from libjs-three (never copied into the tree)
//   GET  /api/scene            groups, cameras, links and their visuals (viewer_scene.h)
//   GET  /api/mesh/N           mesh N's triangles (binary, layout in viewer_scene.h)
//   GET  /api/state            text/event-stream: one "data: {state}" per tick (state_message.h)
//   GET  /api/snapshot         the newest state, once
//   GET  /stream/NAME.mjpg     multipart/x-mixed-replace JPEG frames of camera NAME
//   POST /api/command          {"group": G, "joint": J, "position": rad-or-m}
//   POST /api/stop             {"reason": "..."} (optional body): the rig's emergency stop
//   POST /api/resume           clears the stop, every joint holding where it is
//   POST /api/play             {"playing": true|false}   (a recording)
//   POST /api/seek             {"tick": N}               (a recording)
// A request's answer is {"status": "ok"} or {"status": code, "message": why}, with 400 for a
// request the viewer cannot read, 409 for one the rig refused.
#pragma once

#include "tools/serve/live_feed.h"
#include "tools/serve/viewer_control.h"
#include "tools/serve/viewer_scene.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

namespace eyehand::serve {

// The page's files: installed beside the program (bin/../share/eyehand/serve), else the
// source tree's tools/serve/page the build was configured from.
std::filesystem::path default_page_dir();

struct ServerOptions {
  // Localhost only: on a headless machine, reach it through an SSH tunnel
  // (ssh -L 8080:localhost:8080 host).
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (ViewerServer::port() says which)
  std::filesystem::path page_dir = default_page_dir();
  std::filesystem::path three_dir = "/usr/share/javascript/three";  // Debian's libjs-three
  // Streams (the state and every camera) open at once, over every page; one more is
  // refused (503) so that requests always find a thread.
  int max_streams = 24;
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

class ViewerServer {
 public:
  // Binds and serves on a thread of its own. Throws std::invalid_argument for bad options,
  // std::runtime_error naming the file (and the Debian package) when the page or three.js
  // is missing, or the host and port when it cannot listen there.
  ViewerServer(ViewerScene scene, LiveFeed& feed, ViewerControl& control, ServerOptions options = {});
  // stop()
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  int port() const { return port_; }
  std::string url() const;  // http://HOST:PORT/
  // Closes every connection and returns when they are closed: the feed is closed (every
  // stream ends), the server stops listening, and every connection's thread is joined.
  // Connections are not kept alive between requests, so none is left idle.
  void stop();
  // Streams open now.
  int open_streams() const { return open_streams_.load(); }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  LiveFeed& feed_;
  int port_ = 0;
  std::string host_;
  std::atomic<int> open_streams_{0};
  std::atomic<bool> listened_{false};  // the listening thread has returned
  std::thread thread_;
};

}  // namespace eyehand::serve
