#include "model/input_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace eyehand::model {
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMiB = 1024 * 1024;

[[noreturn]] void fail(const fs::path& file, const std::string& problem) { throw InputError(file, problem); }

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(Fd&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd& operator=(Fd&&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

const char* file_type(mode_t mode) {
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a folder";
  return "not a regular file";
}

std::string bytes_text(std::uintmax_t bytes) {
  char buf[64];
  if (bytes >= kMiB && bytes % kMiB == 0) {
    std::snprintf(buf, sizeof buf, "%ju MiB", bytes / kMiB);
  } else {
    std::snprintf(buf, sizeof buf, "%ju bytes", bytes);
  }
  return buf;
}

// Opened without blocking (O_NONBLOCK: a FIFO's open would wait for a writer) and
// checked by fstat on the descriptor itself, so the file checked is the file read.
struct CheckedFile {
  Fd fd;
  std::uintmax_t size;
};

void check_size(const fs::path& file, InputKind kind, std::uintmax_t size, bool at_least) {
  const std::uintmax_t limit = max_input_bytes(kind);
  if (size <= limit) return;
  fail(file, "is " + std::string(at_least ? "over " + bytes_text(limit) : bytes_text(size)) + ", above the limit of " +
                 bytes_text(limit) + " for a " + input_kind_name(kind));
}

CheckedFile open_checked(const fs::path& file, InputKind kind) {
  CheckedFile f{Fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)), 0};
  if (f.fd.get() < 0) fail(file, std::string("cannot open the file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd.get(), &st) != 0) fail(file, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    fail(file, std::string("is ") + file_type(st.st_mode) + ", not a regular file");
  }
  f.size = static_cast<std::uintmax_t>(st.st_size);
  check_size(file, kind, f.size, false);
  return f;
}

bool opens_a_token(std::string_view line, std::size_t k, std::size_t first) {
  return k == first || std::strchr(" \t[{,:", line[k - 1]) != nullptr;
}

}  // namespace

std::uintmax_t max_input_bytes(InputKind kind) {
  switch (kind) {
    case InputKind::kRigDescription: return 1 * kMiB;
    case InputKind::kUrdf: return 64 * kMiB;
    case InputKind::kMesh: return 512 * kMiB;
    case InputKind::kCsv: return 256 * kMiB;
    case InputKind::kCalibration: return 1 * kMiB;
    case InputKind::kManifest: return 16 * kMiB;
    case InputKind::kImage: return 256 * kMiB;
  }
  return 0;
}

const char* input_kind_name(InputKind kind) {
  switch (kind) {
    case InputKind::kRigDescription: return "rig description";
    case InputKind::kUrdf: return "URDF";
    case InputKind::kMesh: return "mesh";
    case InputKind::kCsv: return "CSV table";
    case InputKind::kCalibration: return "calibration file";
    case InputKind::kManifest: return "manifest";
    case InputKind::kImage: return "image";
  }
  return "file";
}

void check_input_file(const fs::path& file, InputKind kind) { open_checked(file, kind); }

std::string read_input_file(const fs::path& file, InputKind kind) {
  const CheckedFile f = open_checked(file, kind);
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(f.size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd.get(), chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(file, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
    check_size(file, kind, bytes.size(), true);  // it grew while being read
  }
  return bytes;
}

int yaml_nesting_depth(std::string_view text) {
  int deepest = 0;
  int flow = 0;                      // open [ and { (they may span lines)
  std::vector<std::size_t> indents;  // the block structure's open indentations
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    std::size_t first = 0;
    while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
    if (first == line.size() || line[first] == '#' || line[first] == '\r') continue;
    int depth = 0;
    if (flow == 0) {
      while (!indents.empty() && indents.back() > first) indents.pop_back();
      if (indents.empty() || indents.back() < first) indents.push_back(first);
      depth = static_cast<int>(indents.size());
    }
    // Quotes end with their line here: a quoted scalar that spans lines is then read as
    // text, which can only over-count.
    char quote = 0;
    for (std::size_t k = first; k < line.size(); ++k) {
      const char c = line[k];
      if (quote) {
        if (quote == '"' && c == '\\') {
          ++k;
        } else if (c == quote) {
          if (quote == '\'' && k + 1 < line.size() && line[k + 1] == '\'') ++k;
          else quote = 0;
        }
        continue;
      }
      if ((c == '"' || c == '\'') && opens_a_token(line, k, first)) {
        quote = c;
      } else if (c == '[' || c == '{') {
        ++flow;
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      } else if (flow == 0 && (c == '-' || c == '?' || c == ':') && (k + 1 == line.size() || line[k + 1] == ' ') &&
                 (c == ':' || opens_a_token(line, k, first))) {
        ++depth;  // "- - x", "? a", "a: b: c" open a block node on this line
      }
      deepest = std::max(deepest, depth + flow);
    }
    deepest = std::max(deepest, depth + flow);
  }
  return deepest;
}

int xml_nesting_depth(std::string_view text) {
  int depth = 0, deepest = 0;
  std::size_t k = 0;
  const auto skip_past = [&](std::string_view end) {
    const std::size_t at = text.find(end, k);
    k = at == std::string_view::npos ? text.size() : at + end.size();
  };
  while ((k = text.find('<', k)) != std::string_view::npos) {
    const std::string_view rest = text.substr(k);
    if (rest.substr(0, 4) == "<!--") {
      skip_past("-->");
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      skip_past("]]>");
    } else if (rest.substr(0, 2) == "<?") {
      skip_past("?>");
    } else if (rest.substr(0, 2) == "<!") {
      skip_past(">");
    } else if (rest.substr(0, 2) == "</") {
      depth = std::max(0, depth - 1);
      skip_past(">");
    } else {
      // An opening tag: to its '>' past quoted attribute values; "/>" closes it at once.
      char quote = 0;
      std::size_t j = k + 1;
      for (; j < text.size(); ++j) {
        const char c = text[j];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool self_closing = j < text.size() && text[j - 1] == '/';
      if (!self_closing) deepest = std::max(deepest, ++depth);
      k = j < text.size() ? j + 1 : text.size();
    }
  }
  return deepest;
}

void check_nesting_depth(std::string_view text, const std::string& label, int max_depth) {
  std::size_t first = 0;
  while (first < text.size() && std::isspace(static_cast<unsigned char>(text[first]))) ++first;
  const bool xml = first < text.size() && text[first] == '<';
  const int depth = xml ? xml_nesting_depth(text) : yaml_nesting_depth(text);
  if (depth > max_depth) {
    throw std::runtime_error(label + ": nested " + std::to_string(depth) + " levels deep (" + (xml ? "XML" : "YAML") +
                             "), above the limit of " + std::to_string(max_depth));
  }
}

std::string quote_for_message(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t shown = 0;
  for (const char ch : text) {
    if (shown == max_chars) break;
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c == '\\') out += "\\\\";
    else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
    ++shown;
  }
  if (shown < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace eyehand::model
