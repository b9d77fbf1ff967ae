#include "tests/serve/headless_browser.h"

#include <openssl/evp.h>
#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace eyehand::testing {

namespace {

using nlohmann::json;
using clock_type = std::chrono::steady_clock;

std::string base64_decode(const std::string& text) {
  std::string out(3 * (text.size() / 4) + 3, '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(text.data()), static_cast<int>(text.size()));
  if (n < 0) throw std::runtime_error("browser: a screenshot that is not base64");
  std::size_t padding = 0;
  for (auto it = text.rbegin(); it != text.rend() && *it == '='; ++it) ++padding;
  out.resize(static_cast<std::size_t>(n) - padding);
  return out;
}

}  // namespace

HeadlessBrowser::HeadlessBrowser(const std::filesystem::path& profile_dir, int width, int height) {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) {
    throw std::runtime_error("browser: chromium is not installed (Debian package chromium, in tools/deps.txt)");
  }
  int to[2], from[2];
  if (pipe2(to, O_CLOEXEC) != 0 || pipe2(from, O_CLOEXEC) != 0) throw std::runtime_error("browser: pipe failed");
  std::filesystem::create_directories(profile_dir);
  const std::string log = (profile_dir / "chromium.log").string();
  std::vector<std::string> args = {"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                                   "--disable-background-networking", "--disable-component-update", "--disable-sync",
                                   "--no-first-run", "--no-default-browser-check", "--mute-audio",
                                   "--user-data-dir=" + profile_dir.string(), "--remote-debugging-pipe",
                                   "--window-size=" + std::to_string(width) + "," + std::to_string(height), "about:blank"};
  // Everything the child needs is made before fork: between fork and exec of a process
  // with threads, only async-signal-safe calls are allowed.
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("browser: fork failed");
  if (pid_ == 0) {
    setpgid(0, 0);  // its own process group: the browser's helpers end with it
    // Out of the way of 3 and 4 first, whatever numbers the pipes got.
    const int in = fcntl(to[0], F_DUPFD, 10), back = fcntl(from[1], F_DUPFD, 10);
    dup2(in, 3);
    dup2(back, 4);
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) dup2(out, 1), dup2(out, 2);
    execvp("chromium", argv.data());
    _exit(127);
  }
  setpgid(pid_, pid_);
  close(to[0]);
  close(from[1]);
  to_browser_ = to[1];
  from_browser_ = from[0];

  width_ = width;
  height_ = height;
}

void HeadlessBrowser::attach() {
  if (!session_.empty()) return;
  // The page chromium opened: attach to it (flat sessions: its messages carry sessionId).
  const json targets = call("Target.getTargets", json::object(), std::chrono::seconds(30), false);
  std::string page;
  for (const auto& t : targets["targetInfos"]) {
    if (t["type"] == "page") page = t["targetId"];
  }
  if (page.empty()) throw std::runtime_error("browser: chromium opened no page");
  session_ = call("Target.attachToTarget", {{"targetId", page}, {"flatten", true}}, std::chrono::seconds(10), false)["sessionId"];
  call("Page.enable", json::object(), std::chrono::seconds(10));
  call("Runtime.enable", json::object(), std::chrono::seconds(10));
  call("Emulation.setDeviceMetricsOverride",
       {{"width", width_}, {"height", height_}, {"deviceScaleFactor", 1}, {"mobile", false}}, std::chrono::seconds(10));
}

HeadlessBrowser::~HeadlessBrowser() {
  if (pid_ <= 0) return;
  // Nothing of the profile is kept, so the browser need not shut down in order: its whole
  // process group goes at once.
  kill(-pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  close(to_browser_);
  close(from_browser_);
}

json HeadlessBrowser::receive(clock_type::time_point deadline) {
  for (;;) {
    const auto end = pending_.find('\0');
    if (end != std::string::npos) {
      json message = json::parse(pending_.substr(0, end));
      pending_.erase(0, end + 1);
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock_type::now()).count();
    if (left <= 0) throw std::runtime_error("browser: no answer from chromium in time");
    pollfd p{from_browser_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[65536];
    const ssize_t n = read(from_browser_, buffer, sizeof buffer);
    if (n <= 0) throw std::runtime_error("browser: chromium closed its pipe (see chromium.log in its profile)");
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
}

json HeadlessBrowser::call(const std::string& method, const json& params, std::chrono::milliseconds timeout, bool in_page) {
  const int id = next_id_++;
  json message = {{"id", id}, {"method", method}, {"params", params}};
  if (in_page) message["sessionId"] = session_;
  const std::string text = message.dump() + std::string(1, '\0');
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = write(to_browser_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("browser: cannot write to chromium");
    done += static_cast<std::size_t>(n);
  }
  const auto deadline = clock_type::now() + timeout;
  for (;;) {
    json reply = receive(deadline);
    if (!reply.contains("id")) {
      events_.push_back(std::move(reply));
      continue;
    }
    if (reply["id"] != id) continue;
    if (reply.contains("error")) throw std::runtime_error("browser: " + method + ": " + reply["error"].dump());
    return reply["result"];
  }
}

void HeadlessBrowser::wait_event(const std::string& method, std::chrono::milliseconds timeout) {
  const auto deadline = clock_type::now() + timeout;
  for (;;) {
    auto it = std::find_if(events_.begin(), events_.end(), [&](const json& e) { return e.value("method", "") == method; });
    if (it != events_.end()) {
      events_.erase(events_.begin(), it + 1);
      return;
    }
    events_.push_back(receive(deadline));
  }
}

void HeadlessBrowser::navigate(const std::string& url, std::chrono::milliseconds timeout) {
  attach();
  events_.clear();
  const json result = call("Page.navigate", {{"url", url}}, timeout);
  if (result.contains("errorText")) throw std::runtime_error("browser: cannot load " + url + ": " + result["errorText"].dump());
  wait_event("Page.loadEventFired", timeout);
}

json HeadlessBrowser::evaluate(const std::string& expression, std::chrono::milliseconds timeout) {
  attach();
  const json result = call("Runtime.evaluate",
                           {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true},
                            {"timeout", timeout.count()}},
                           timeout + std::chrono::seconds(2));
  if (result.contains("exceptionDetails")) {
    throw std::runtime_error("browser: the page threw: " + result["exceptionDetails"].dump());
  }
  return result["result"].value("value", json());
}

cv::Mat HeadlessBrowser::screenshot() {
  attach();
  const json result = call("Page.captureScreenshot", {{"format", "png"}}, std::chrono::seconds(20));
  const std::string png = base64_decode(result["data"].get<std::string>());
  cv::Mat image = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error("browser: the screenshot is not a PNG OpenCV can read");
  return image;
}

}  // namespace eyehand::testing
