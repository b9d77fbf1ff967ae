// Trained weights depend on the source and the seed only, not on the CPU.
//
// 1. A known-seed training against a scalar reference written here, plain loops in the
//    library's operation order, compiled with -ffp-contract=off (tests/learner/CMakeLists.txt),
//    so it never uses a fused multiply-add: the weights must agree bit for bit. A library that
//    used FMA on this CPU (it once did, in a runtime-dispatched clone) fails here.
// 2. The same training in a child process that tells the C library the CPU has no AVX2 or FMA
//    (GLIBC_TUNABLES): glibc then picks its non-FMA math functions, as on an older CPU. The
//    weights' digest must equal this process's. A library that took exp() from the C library
//    fails here (glibc's FMA and non-FMA exp differ in the last bit for some inputs).
#include "learner/hebbian_network.h"
#include "learner/hebbian_io.h"
#include "learner/neuron_allocation.h"

#include <gtest/gtest.h>

#include <sleef.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

extern char** environ;

namespace eyehand::learner {
namespace {

constexpr int kSamples = 3000;
constexpr std::uint64_t kSeed = 20240611;

// Normalised training samples on a smooth 3 <- 2 map, from a fixed generator. Polynomials only:
// the C library's sin() would itself differ between the two processes.
void samples(Eigen::MatrixXd& s01, Eigen::MatrixXd& m01) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  s01.resize(kSamples, 3);
  m01.resize(kSamples, 2);
  for (int r = 0; r < kSamples; ++r) {
    const double a = U(rng), b = U(rng), u = 2.0 * a - 1.0;
    m01.row(r) << a, b;
    s01.row(r) << 0.5 + 0.4 * u * (1.0 - u * u / 6.0) * b, 0.2 + 0.6 * b * b, 0.9 - 0.5 * a;
  }
}

// The library's network for these samples: histogram-equalised sensory neurons, uniform motor
// neurons, the default sigma, eta and C, trained once over the samples.
HebbianNetwork library_training() {
  Eigen::MatrixXd s01, m01;
  samples(s01, m01);
  HebbianConfig config;
  config.seed = kSeed;
  NetworkShape shape = NetworkShape::fit(config, s01, m01);
  HebbianNetwork net(shape);
  for (int r = 0; r < kSamples; ++r) net.train_step_normalised(s01.row(r).transpose(), m01.row(r).transpose());
  return net;
}

// --- the scalar reference ------------------------------------------------------------------

struct Sparse {
  std::vector<int> index;
  std::vector<double> value;
};

// Truncated, normalised Gaussian activity (population_code.h), one dimension at a time, then
// the outer product, last dimension fastest. exp and log are SLEEF's deterministic ones, the
// functions the library's contract names.
Sparse reference_encode(const PopulationCode& p, const Eigen::VectorXd& x) {
  const int dims = p.dimensions();
  const double log_cutoff = Sleef_cinz_logd1_u10purec(p.cutoff());
  std::vector<std::vector<int>> kept_index(dims);
  std::vector<std::vector<double>> kept_value(dims);
  for (int d = 0; d < dims; ++d) {
    double best = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < p.neurons(d); ++j) {
      const double z = (x[d] - p.centres(d)[j]) / p.sigmas(d)[j];
      if (-0.5 * z * z > best) best = -0.5 * z * z;
    }
    double sum = 0.0;
    for (int j = 0; j < p.neurons(d); ++j) {
      const double z = (x[d] - p.centres(d)[j]) / p.sigmas(d)[j];
      const double rel = -0.5 * z * z - best;
      if (rel >= log_cutoff) {
        kept_index[d].push_back(j);
        kept_value[d].push_back(Sleef_cinz_expd1_u10purec(rel));
        sum += kept_value[d].back();
      }
    }
    for (double& v : kept_value[d]) v /= sum;
  }
  Sparse out;
  std::vector<std::size_t> pos(dims, 0);
  std::size_t count = 1;
  for (int d = 0; d < dims; ++d) count *= kept_index[d].size();
  for (std::size_t k = 0; k < count; ++k) {
    int flat = 0, stride = 1;
    for (int d = dims - 1; d >= 0; --d) {
      flat += kept_index[d][pos[d]] * stride;
      stride *= p.neurons(d);
    }
    double v = 1.0;
    for (int d = 0; d < dims; ++d) v *= kept_value[d][pos[d]];
    out.index.push_back(flat);
    out.value.push_back(v);
    for (int d = dims - 1; d >= 0; --d) {
      if (++pos[d] < kept_index[d].size()) break;
      pos[d] = 0;
    }
  }
  return out;
}

// W(i, k) = scale(i) S(i, k), S sensory-major, with the running row sums of S.
struct ReferenceWeights {
  int rows, cols;
  std::vector<double> S, scale, row_sum;
};

ReferenceWeights reference_random(int rows, int cols, std::uint64_t seed) {
  ReferenceWeights w{rows, cols, std::vector<double>(std::size_t(rows) * cols), std::vector<double>(rows),
                     std::vector<double>(rows)};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int i = 0; i < rows; ++i) {
    double sum = 0.0;
    for (int k = 0; k < cols; ++k) {
      w.S[std::size_t(k) * rows + i] = 1.0 - uniform(rng);
      sum += w.S[std::size_t(k) * rows + i];
    }
    w.row_sum[i] = sum;
    w.scale[i] = 1.0 / sum;
  }
  return w;
}

// ma = W pv + C pe; W += eta ma pv^T; rows renormalised (hebbian_network.h).
void reference_update(ReferenceWeights& w, const Sparse& pv, const std::vector<double>& pe, double eta, double c) {
  std::vector<double> ma(w.rows, 0.0), step(w.rows);
  for (std::size_t k = 0; k < pv.index.size(); ++k)
    for (int i = 0; i < w.rows; ++i) {
      const double product = pv.value[k] * w.S[std::size_t(pv.index[k]) * w.rows + i];
      ma[i] = ma[i] + product;
    }
  for (int i = 0; i < w.rows; ++i) ma[i] = ma[i] * w.scale[i];
  double pv_sum = 0.0;
  for (double v : pv.value) pv_sum += v;
  for (int i = 0; i < w.rows; ++i) {
    const double activity = ma[i] + c * pe[i];
    step[i] = eta * activity / w.scale[i];
    w.row_sum[i] = w.row_sum[i] + step[i] * pv_sum;
  }
  for (std::size_t k = 0; k < pv.index.size(); ++k)
    for (int i = 0; i < w.rows; ++i) {
      double& s = w.S[std::size_t(pv.index[k]) * w.rows + i];
      s = s + pv.value[k] * step[i];
    }
  for (int i = 0; i < w.rows; ++i) {
    w.scale[i] = 1.0 / w.row_sum[i];
    if (w.scale[i] < 1e-150) ADD_FAILURE() << "the reference does not fold rows; this training should not need it";
  }
}

std::string first_difference(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  if (a.size() != b.size()) return std::string(what) + ": sizes differ";
  std::size_t count = 0, first = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0 && count++ == 0) first = i;
  if (count == 0) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %zu of %zu differ, first at %zu: %.17g vs %.17g", what, count, a.size(), first,
                a[first], b[first]);
  return buf;
}

TEST(HebbianDeterminism, KnownSeedTrainingEqualsAScalarReferenceWithoutFmaBitForBit) {
  const HebbianNetwork net = library_training();
  Eigen::MatrixXd s01, m01;
  samples(s01, m01);
  const NetworkShape& shape = net.shape();
  ReferenceWeights ref = reference_random(shape.motor.size(), shape.sensory.size(), kSeed);
  for (int r = 0; r < kSamples; ++r) {
    const Sparse pv = reference_encode(shape.sensory, s01.row(r).transpose());
    const Sparse pe_sparse = reference_encode(shape.motor, m01.row(r).transpose());
    std::vector<double> pe(shape.motor.size(), 0.0);
    for (std::size_t k = 0; k < pe_sparse.index.size(); ++k) pe[pe_sparse.index[k]] = pe_sparse.value[k];
    reference_update(ref, pv, pe, shape.config.eta, shape.config.training_weight);
  }
  EXPECT_EQ(first_difference(net.weights().unscaled(), ref.S, "S"), "");
  EXPECT_EQ(first_difference(net.weights().scale(), ref.scale, "scale"), "");
  // The training did something: the weights moved far from the initial random ones.
  const ReferenceWeights initial = reference_random(shape.motor.size(), shape.sensory.size(), kSeed);
  EXPECT_NE(first_difference(initial.S, ref.S, "S"), "");
}

// The digest of the trained weights, the bytes save_hebbian would store.
std::uint64_t weights_digest(const HebbianNetwork& net) {
  const auto& s = net.weights().unscaled();
  const auto& c = net.weights().scale();
  return fnv1a64(s.data(), s.size() * sizeof(double)) ^ (fnv1a64(c.data(), c.size() * sizeof(double)) * 31);
}

constexpr const char* kChildOutput = "EYEHAND_DETERMINISM_DIGEST_OUT";

TEST(HebbianDeterminism, SameWeightsWhenTheCLibraryBelievesTheCpuHasNoFma) {
  const std::uint64_t digest = weights_digest(library_training());
  if (const char* out = std::getenv(kChildOutput)) {  // the child: report and stop
    std::ofstream(out) << digest << '\n';
    return;
  }
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("eyehand_determinism_" + std::to_string(::getpid()) + ".txt");
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "GLIBC_TUNABLES=", 15) != 0) env_strings.emplace_back(*e);
  env_strings.push_back("GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F");
  env_strings.push_back(std::string(kChildOutput) + "=" + out.string());
  std::vector<char*> env;
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::string filter = "--gtest_filter=HebbianDeterminism.SameWeightsWhenTheCLibraryBelievesTheCpuHasNoFma";
  char* argv[] = {self.data(), filter.data(), nullptr};
  posix_spawn_file_actions_t quiet;  // the child's own test report would only confuse this one's
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self.c_str(), &quiet, nullptr, argv, env.data());
  posix_spawn_file_actions_destroy(&quiet);
  ASSERT_EQ(spawned, 0) << std::strerror(spawned);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  std::uint64_t child = 0;
  std::ifstream(out) >> child;
  std::filesystem::remove(out);
  EXPECT_EQ(child, digest);
}

}  // namespace
}  // namespace eyehand::learner
