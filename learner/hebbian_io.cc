#include "learner/hebbian_io.h"

#include "model/core/atomic_file.h"
// Numbers as text through to_chars / from_chars: they ignore the C and C++ locales, and a
// host that chose de_DE.UTF-8 still writes "0.5", which any host reads back exactly.
#include "model/core/number_text.h"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace eyehand::learner {

static_assert(std::endian::native == std::endian::little, "the weight format stores little-endian doubles");

namespace {

constexpr const char* kLayout = "sensory_major_f64le";
constexpr const char* kTrailerPrefix = "\nchecksum fnv1a64 ";
constexpr std::size_t kTrailerSize = 18 + 16 + 1;

// A stream for the header's integers and keys: the classic locale, not the global one.
std::ostringstream classic_stream() {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  return s;
}

std::string join(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += exact_number(v[i]);
  }
  return out;
}

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The parsed header: each key's whitespace-separated tokens.
class Header {
 public:
  Header(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file_ + ": " + what); }
  void add(const std::string& line) {
    std::istringstream s(line);
    s.imbue(std::locale::classic());
    std::string key, tok;
    s >> key;
    if (key.empty()) fail("empty header line");
    std::vector<std::string> toks;
    while (s >> tok) toks.push_back(tok);
    if (!fields_.emplace(key, toks).second) fail("header field '" + key + "' appears twice");
  }
  const std::vector<std::string>& tokens(const std::string& key) {
    auto it = fields_.find(key);
    if (it == fields_.end()) fail("header field '" + key + "' is missing");
    used_.insert(key);
    return it->second;
  }
  std::string text(const std::string& key) {
    const auto& t = tokens(key);
    if (t.size() != 1) fail("header field '" + key + "' must have one value");
    return t[0];
  }
  std::vector<double> doubles(const std::string& key, std::size_t expected) {
    const auto& t = tokens(key);
    if (t.size() != expected)
      fail("header field '" + key + "' has " + std::to_string(t.size()) + " values, expected " + std::to_string(expected));
    std::vector<double> v;
    for (const auto& s : t) {
      double d = 0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
      if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(d))
        fail("header field '" + key + "' has a bad number '" + s + "'");
      v.push_back(d);
    }
    return v;
  }
  double real(const std::string& key) { return doubles(key, 1)[0]; }
  bool has(const std::string& key) const { return fields_.count(key) != 0; }
  // An integer in [lo, hi]: nothing is narrowed silently (2^32 + 10 neurons is not 10).
  long long integer(const std::string& key, long long lo, long long hi) { return in_range(key, integer(key), lo, hi); }
  long long integer(const std::string& key) { return to_integer(key, text(key)); }
  // Token i of a key with several values, as an integer in [lo, hi].
  long long integer_at(const std::string& key, std::size_t i, long long lo, long long hi) {
    return in_range(key, to_integer(key, tokens(key).at(i)), lo, hi);
  }
  std::uint64_t unsigned_integer(const std::string& key) {
    const std::string s = text(key);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || s[0] == '-' || end == s.c_str() || *end != '\0' || errno == ERANGE)
      fail("header field '" + key + "' has a bad unsigned integer '" + s + "'");
    return v;
  }
  long long to_integer(const std::string& key, const std::string& s) const {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE) fail("header field '" + key + "' has a bad integer '" + s + "'");
    return v;
  }
  long long in_range(const std::string& key, long long v, long long lo, long long hi) const {
    if (v < lo || v > hi)
      fail("header field '" + key + "' = " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    return v;
  }
  void check_all_used() const {
    for (const auto& [key, _] : fields_)
      if (!used_.count(key)) fail("unknown header field '" + key + "'");
  }

 private:
  std::string file_;
  std::map<std::string, std::vector<std::string>> fields_;
  std::set<std::string> used_;
};

}  // namespace

void save_hebbian(const HebbianNetwork& network, const std::string& path) {
  const NetworkShape& shape = network.shape();
  const HebbianConfig& c = shape.config;
  std::ostringstream h = classic_stream();
  h << kHebbianFormat << '\n';
  h << "neurons_per_dim " << c.neurons_per_dim << '\n'
    << "sigma " << exact_number(c.sigma) << '\n'
    << "eta " << exact_number(c.eta) << '\n'
    << "training_weight " << exact_number(c.training_weight) << '\n'
    << "sensory_allocation " << to_string(c.sensory_allocation) << '\n'
    << "motor_allocation " << to_string(c.motor_allocation) << '\n'
    << "seed " << c.seed << '\n'
    << "epochs " << c.epochs << '\n'
    << "sigma_follows_spacing " << (c.sigma_follows_spacing ? 1 : 0) << '\n'
    << "readout " << to_string(c.readout) << '\n'
    << "local_peak_radius " << c.local_peak_radius << '\n'
    << "activity_cutoff " << exact_number(c.activity_cutoff) << '\n';
  // Only when set, so that every network with N along each dimension keeps its bytes.
  if (!c.sensory_neurons.empty()) {
    h << "sensory_neurons";
    for (int n : c.sensory_neurons) h << ' ' << n;
    h << '\n';
  }
  h
    << "updates " << network.updates() << '\n'
    << "sensory_dims " << shape.sensory.dimensions() << '\n'
    << "motor_dims " << shape.motor.dimensions() << '\n';
  for (int d = 0; d < shape.sensory.dimensions(); ++d)
    h << "sensory_centres_" << d << ' ' << join(shape.sensory.centres(d)) << '\n'
      << "sensory_sigmas_" << d << ' ' << join(shape.sensory.sigmas(d)) << '\n';
  for (int d = 0; d < shape.motor.dimensions(); ++d)
    h << "motor_centres_" << d << ' ' << join(shape.motor.centres(d)) << '\n'
      << "motor_sigmas_" << d << ' ' << join(shape.motor.sigmas(d)) << '\n';
  for (const auto& [name, s] : {std::pair{"sensory", &shape.sensory_scaler}, std::pair{"motor", &shape.motor_scaler}})
    h << name << "_scaler_in_min " << join(to_std(s->in_min())) << '\n'
      << name << "_scaler_in_max " << join(to_std(s->in_max())) << '\n'
      << name << "_scaler_out " << exact_number(s->out_lo()) << ' ' << exact_number(s->out_hi()) << '\n';
  const HebbianWeights& w = network.weights();
  h << "weights_rows " << w.rows() << '\n' << "weights_cols " << w.cols() << '\n' << "weights_layout " << kLayout << '\n';
  h << "end_header\n";

  std::string bytes = h.str();
  const auto append = [&](const std::vector<double>& v) {
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  };
  append(w.unscaled());
  append(w.scale());
  const std::uint64_t sum = fnv1a64(bytes.data(), bytes.size());
  bytes += kTrailerPrefix + hex64(sum) + "\n";
  write_file_atomic(path, bytes);
}

HebbianNetwork load_hebbian(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": read failed: " + std::strerror(errno));
  return parse_hebbian(bytes, path);
}

HebbianNetwork parse_hebbian(std::string_view bytes, const std::string& source) {
  Header header(source);

  const std::size_t first_nl = bytes.find('\n');
  const std::string first(bytes.substr(0, first_nl));
  if (first.rfind("eyehand-hebbian ", 0) != 0) header.fail("not an eyehand-hebbian file (first line '" + first.substr(0, 40) + "')");
  if (first != kHebbianFormat)
    header.fail("unsupported version '" + first.substr(16) + "', this build reads '" + kHebbianFormat + "'");

  if (bytes.size() < kTrailerSize || bytes.compare(bytes.size() - kTrailerSize, 18, kTrailerPrefix) != 0 ||
      bytes.back() != '\n')
    header.fail("truncated: the checksum trailer is missing");
  const std::string stored(bytes.substr(bytes.size() - 17, 16));
  const std::size_t body_size = bytes.size() - kTrailerSize;
  const std::string actual = hex64(fnv1a64(bytes.data(), body_size));
  if (stored != actual) header.fail("corrupt: checksum " + actual + " does not match the stored " + stored);

  const std::string end_marker = "\nend_header\n";
  const std::size_t end = bytes.find(end_marker);
  if (end == std::string::npos || end > body_size) header.fail("header has no end_header line");
  {
    std::istringstream lines(std::string(bytes.substr(first_nl + 1, end - first_nl - 1)));
    std::string line;
    while (std::getline(lines, line)) header.add(line);
  }

  HebbianConfig c;
  constexpr long long kIntMax = std::numeric_limits<int>::max();
  c.neurons_per_dim = static_cast<int>(header.integer("neurons_per_dim", 0, kIntMax));
  c.sigma = header.real("sigma");
  c.eta = header.real("eta");
  c.training_weight = header.real("training_weight");
  try {
    c.sensory_allocation = allocation_from_string(header.text("sensory_allocation"));
    c.motor_allocation = allocation_from_string(header.text("motor_allocation"));
    c.readout = readout_from_string(header.text("readout"));
  } catch (const std::invalid_argument& e) {
    header.fail(e.what());
  }
  c.seed = header.unsigned_integer("seed");
  c.epochs = static_cast<int>(header.integer("epochs", 0, kIntMax));
  c.sigma_follows_spacing = header.integer("sigma_follows_spacing", 0, 1) != 0;
  c.local_peak_radius = static_cast<int>(header.integer("local_peak_radius", 0, kIntMax));
  c.activity_cutoff = header.real("activity_cutoff");
  if (header.has("sensory_neurons"))
    for (std::size_t d = 0; d < header.tokens("sensory_neurons").size(); ++d)
      c.sensory_neurons.push_back(static_cast<int>(header.integer_at("sensory_neurons", d, 0, kIntMax)));
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    header.fail(e.what());
  }
  const long updates = static_cast<long>(header.integer("updates", 0, std::numeric_limits<long>::max()));
  const long long sensory_dims = header.integer("sensory_dims", 1, 6), motor_dims = header.integer("motor_dims", 1, 6);
  const std::size_t n = static_cast<std::size_t>(c.neurons_per_dim);
  if (!c.sensory_neurons.empty() && static_cast<long long>(c.sensory_neurons.size()) != sensory_dims)
    header.fail("header field 'sensory_neurons' has " + std::to_string(c.sensory_neurons.size()) + " values, expected " +
                std::to_string(sensory_dims));

  NetworkShape shape;
  shape.config = c;
  try {
    auto population = [&](const std::string& name, long long dims) {
      std::vector<std::vector<double>> centres, sigmas;
      for (long long d = 0; d < dims; ++d) {
        const std::size_t nd = name == "sensory" ? static_cast<std::size_t>(c.sensory_neurons_along(d)) : n;
        centres.push_back(header.doubles(name + "_centres_" + std::to_string(d), nd));
        sigmas.push_back(header.doubles(name + "_sigmas_" + std::to_string(d), nd));
      }
      return PopulationCode(centres, sigmas, c.activity_cutoff);
    };
    shape.sensory = population("sensory", sensory_dims);
    shape.motor = population("motor", motor_dims);
    auto scaler = [&](const std::string& name, long long dims) {
      const auto lo = header.doubles(name + "_scaler_in_min", dims), hi = header.doubles(name + "_scaler_in_max", dims);
      const auto out = header.doubles(name + "_scaler_out", 2);
      return LinearScaler::from_range(Eigen::Map<const Eigen::VectorXd>(lo.data(), dims),
                                      Eigen::Map<const Eigen::VectorXd>(hi.data(), dims), out[0], out[1]);
    };
    shape.sensory_scaler = scaler("sensory", sensory_dims);
    shape.motor_scaler = scaler("motor", motor_dims);
  } catch (const std::invalid_argument& e) {
    header.fail(e.what());
  }

  const long long rows = header.integer("weights_rows"), cols = header.integer("weights_cols");
  if (rows != shape.motor.size() || cols != shape.sensory.size())
    header.fail("weights are " + std::to_string(rows) + " x " + std::to_string(cols) + " but the header's populations need " +
                std::to_string(shape.motor.size()) + " x " + std::to_string(shape.sensory.size()));
  if (header.text("weights_layout") != kLayout)
    header.fail("weights_layout '" + header.text("weights_layout") + "' is not '" + kLayout + "'");
  header.check_all_used();

  const std::size_t data_start = end + end_marker.size();
  const std::size_t count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const std::size_t expected = (count + static_cast<std::size_t>(rows)) * sizeof(double);
  if (body_size - data_start != expected)
    header.fail("weight data is " + std::to_string(body_size - data_start) + " bytes, expected " + std::to_string(expected));
  std::vector<double> unscaled(count), scale(static_cast<std::size_t>(rows));
  std::memcpy(unscaled.data(), bytes.data() + data_start, count * sizeof(double));
  std::memcpy(scale.data(), bytes.data() + data_start + count * sizeof(double), scale.size() * sizeof(double));
  try {
    return HebbianNetwork(std::move(shape),
                          HebbianWeights::from_parts(static_cast<int>(rows), static_cast<int>(cols), std::move(unscaled),
                                                     std::move(scale)),
                          updates);
  } catch (const std::invalid_argument& e) {
    header.fail(e.what());
  }
}

void write_training_samples_csv(const std::string& path, const NetworkShape& shape, const Eigen::MatrixXd& sensory_raw,
                                const Eigen::MatrixXd& motor_raw) {
  if (sensory_raw.rows() != motor_raw.rows() || sensory_raw.cols() != shape.sensory.dimensions() ||
      motor_raw.cols() != shape.motor.dimensions())
    throw std::invalid_argument("write_training_samples_csv: sample matrices do not match the network's dimensions");
  const Eigen::MatrixXd s01 = shape.sensory_scaler.transform_rows(sensory_raw);
  const Eigen::MatrixXd m01 = shape.motor_scaler.transform_rows(motor_raw);
  std::ostringstream out = classic_stream();
  bool first_name = true;
  for (const char* prefix : {"s", "m"})
    for (const char* suffix : {"_raw", "_norm"})
      for (Eigen::Index d = 0; d < (*prefix == 's' ? sensory_raw.cols() : motor_raw.cols()); ++d) {
        out << (first_name ? "" : ",") << prefix << d << suffix;
        first_name = false;
      }
  out << '\n';
  for (Eigen::Index r = 0; r < sensory_raw.rows(); ++r) {
    bool first = true;
    for (const Eigen::MatrixXd* m : {&sensory_raw, &s01, &motor_raw, &m01})
      for (Eigen::Index d = 0; d < m->cols(); ++d) {
        out << (first ? "" : ",") << exact_number((*m)(r, d));
        first = false;
      }
    out << '\n';
  }
  write_file_atomic(path, out.str());
}

}  // namespace eyehand::learner
