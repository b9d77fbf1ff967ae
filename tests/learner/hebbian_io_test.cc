#include "learner/hebbian_io.h"

#include "model/core/atomic_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include <unistd.h>

namespace eyehand::learner {
namespace {

const std::string kFixtures = std::string(EYEHAND_TEST_FIXTURES) + "/learner/";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("eyehand_hebbian_io_" + std::to_string(::getpid()) + "_" + name)).string();
}

HebbianNetwork trained(HebbianConfig c = {}) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd m(2000, 2), s(2000, 3);
  for (int r = 0; r < 2000; ++r) {
    m(r, 0) = U(rng);
    m(r, 1) = U(rng);
    s.row(r) << m(r, 0) + 0.2 * m(r, 1), std::sin(m(r, 1)), m(r, 0) * m(r, 1);
  }
  return fit_hebbian(c, s, m);
}

// Expects load_hebbian(path) to throw a runtime_error whose message names the file and contains `what`.
void expect_rejected(const std::string& path, const std::string& what) {
  try {
    load_hebbian(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(HebbianIo, Fnv1aMatchesPublishedVectors) {
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
}

TEST(HebbianIo, SaveThenLoadGivesBitIdenticalPredictions) {
  for (bool options : {false, true}) {
    HebbianConfig c;
    if (options) {
      c.sigma_follows_spacing = true;
      c.readout = Readout::local_peak;
      c.seed = 77;
    }
    const HebbianNetwork net = trained(c);
    const std::string path = temp_path("roundtrip.ehb");
    save_hebbian(net, path);
    EXPECT_FALSE(std::filesystem::exists(partial_path(path)));
    const HebbianNetwork back = load_hebbian(path);
    EXPECT_EQ(back.weights().unscaled(), net.weights().unscaled());
    EXPECT_EQ(back.weights().scale(), net.weights().scale());
    EXPECT_EQ(back.updates(), net.updates());
    EXPECT_EQ(back.shape().config.seed, c.seed);
    EXPECT_EQ(back.shape().config.readout, c.readout);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> U(-1.2, 1.2);
    for (int t = 0; t < 200; ++t) {
      const Eigen::Vector3d x(U(rng), U(rng), U(rng));
      const Eigen::VectorXd a = net.predict(x), b = back.predict(x);
      ASSERT_EQ(a[0], b[0]);  // bit-identical, not merely close
      ASSERT_EQ(a[1], b[1]);
    }
    // Training continues identically after a reload.
    HebbianNetwork x1 = net, x2 = back;
    x1.train_step(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector2d(0.4, -0.5));
    x2.train_step(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector2d(0.4, -0.5));
    EXPECT_EQ(x1.weights().unscaled(), x2.weights().unscaled());
    std::filesystem::remove(path);
  }
}

TEST(HebbianIo, StoredFixtureStillLoads) {
  const HebbianNetwork net = load_hebbian(kFixtures + "valid_small.ehb");
  EXPECT_EQ(net.weights().rows(), 4);
  EXPECT_EQ(net.weights().cols(), 8);
  EXPECT_LT((net.weights().row_sums().array() - 1.0).abs().maxCoeff(), 1e-12);
  EXPECT_TRUE(net.predict(Eigen::Vector3d(0.2, 0.1, 0.0)).allFinite());
}

// The fuzzer's seeds (tests/fuzz/corpus/hebbian_network) are valid networks: a format change
// that broke them would leave the fuzzer mutating files that never load.
TEST(HebbianIo, EveryFuzzSeedLoadsAndPredicts) {
  const std::filesystem::path corpus = std::filesystem::path(EYEHAND_TEST_FIXTURES) / "../fuzz/corpus/hebbian_network";
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    const HebbianNetwork net = load_hebbian(entry.path().string());
    EXPECT_TRUE(net.predict(net.shape().sensory_scaler.in_min()).allFinite()) << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 3);
}

TEST(HebbianIo, BrokenFilesAreRejectedNamingTheFileAndTheProblem) {
  expect_rejected(kFixtures + "wrong_version.ehb", "unsupported version 'v2'");
  expect_rejected(kFixtures + "truncated.ehb", "truncated");
  expect_rejected(kFixtures + "corrupt_checksum.ehb", "checksum");
  expect_rejected(kFixtures + "mismatched_shape.ehb", "weights are 5 x 8");
  expect_rejected(kFixtures + "bad_field.ehb", "'sigma'");
  expect_rejected(kFixtures + "not_hebbian.ehb", "not an eyehand-hebbian file");
  expect_rejected(kFixtures + "does_not_exist.ehb", "cannot open");
}

// A saved network's bytes with the weight block rewritten by `edit` (S then the row scales,
// as doubles) and a fresh, valid checksum: a well-formed file with the given weights.
std::string with_weights(const std::string& saved, const std::function<void(std::vector<double>&)>& edit) {
  const std::size_t data = saved.find("\nend_header\n") + std::string("\nend_header\n").size();
  const std::size_t trailer = saved.size() - 35;  // "\nchecksum fnv1a64 " + 16 hex + "\n"
  std::vector<double> values((trailer - data) / sizeof(double));
  std::memcpy(values.data(), saved.data() + data, values.size() * sizeof(double));
  edit(values);
  std::string body = saved.substr(0, data);
  body.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(body.data(), body.size())));
  return body + "\nchecksum fnv1a64 " + hex + "\n";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(HebbianIo, WeightsThatNoTrainingCanGiveAreRejectedAtLoad) {
  const HebbianNetwork net = trained();
  const std::string path = temp_path("weights.ehb");
  save_hebbian(net, path);
  const std::string saved = read_all(path);
  const std::size_t rows = net.weights().rows(), count = net.weights().unscaled().size();
  // The file rewritten with its own weights loads: the helper itself is sound.
  write_all(path, with_weights(saved, [](std::vector<double>&) {}));
  EXPECT_EQ(load_hebbian(path).weights().unscaled(), net.weights().unscaled());
  // All weights zero (a zero S with the stored scales): recall would have no activity at all.
  write_all(path, with_weights(saved, [&](std::vector<double>& v) { std::fill(v.begin(), v.begin() + count, 0.0); }));
  expect_rejected(path, "every weight of row 0 is zero");
  // One motor neuron's weights all zero.
  write_all(path, with_weights(saved, [&](std::vector<double>& v) {
    for (std::size_t k = 0; k < count / rows; ++k) v[k * rows + 3] = 0.0;
  }));
  expect_rejected(path, "every weight of row 3 is zero");
  // A single zero weight, the rest renormalised: still impossible after training.
  write_all(path, with_weights(saved, [&](std::vector<double>& v) {
    v[5 * rows + 2] = 0.0;
    double sum = 0.0;
    for (std::size_t k = 0; k < count / rows; ++k) sum += v[k * rows + 2];
    v[count + 2] = 1.0 / sum;
  }));
  expect_rejected(path, "row 2 has 1 zero weight(s)");
  // A row that does not sum to 1.
  write_all(path, with_weights(saved, [&](std::vector<double>& v) { v[count + 7] *= 1.5; }));
  expect_rejected(path, "row 7 sums to ");
  // A negative scale.
  write_all(path, with_weights(saved, [&](std::vector<double>& v) { v[count] = -v[count]; }));
  expect_rejected(path, "row 0 scale");
  std::filesystem::remove(path);
}

TEST(HebbianIo, IntegersOutOfRangeAreNamedNotNarrowed) {
  const std::string path = temp_path("integers.ehb");
  save_hebbian(trained(), path);
  const std::string saved = read_all(path);
  // Replaces one header line's value and fixes the checksum, so only the value is wrong.
  const auto with_field = [&](const std::string& key, const std::string& value) {
    std::string bytes = saved;
    const std::size_t at = bytes.find("\n" + key + " ") + 1;
    const std::size_t eol = bytes.find('\n', at);
    bytes.replace(at, eol - at, key + " " + value);
    const std::size_t body = bytes.size() - 35;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes.data(), body)));
    bytes.replace(body + 18, 16, hex);
    return bytes;
  };
  write_all(path, with_field("neurons_per_dim", "4294967306"));  // 2^32 + 10
  expect_rejected(path, "'neurons_per_dim' = 4294967306 is outside");
  write_all(path, with_field("sigma_follows_spacing", "7"));
  expect_rejected(path, "'sigma_follows_spacing' = 7 is outside [0, 1]");
  write_all(path, with_field("updates", "-3"));
  expect_rejected(path, "'updates' = -3 is outside");
  write_all(path, with_field("sensory_dims", "9"));
  expect_rejected(path, "'sensory_dims' = 9 is outside [1, 6]");
  std::filesystem::remove(path);
}

TEST(HebbianIo, SaveToAnUnwritablePlaceThrowsNamingIt) {
  const std::string path = "/nonexistent-dir/net.ehb";
  try {
    save_hebbian(trained(), path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/net.ehb"), std::string::npos) << e.what();
  }
}

TEST(HebbianIo, TrainingSamplesCsvHasRawAndNormalisedColumns) {
  Eigen::MatrixXd m(3, 2), s(3, 3);
  m << 0, 1, 1, 3, 2, 2;
  s << 10, 0, 5, 20, 1, 5, 30, 2, 6;
  const NetworkShape shape = NetworkShape::fit(HebbianConfig{}, s, m);
  const std::string path = temp_path("samples.csv");
  write_training_samples_csv(path, shape, s, m);
  std::ifstream in(path);
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(row0, "10,0,5,0,0,0,0,1,0,0");
  EXPECT_EQ(header, "s0_raw,s1_raw,s2_raw,s0_norm,s1_norm,s2_norm,m0_raw,m1_raw,m0_norm,m1_norm");
  EXPECT_EQ(row1, "20,1,5,0.5,0.5,0,1,3,0.5,1");
  std::filesystem::remove(path);
  EXPECT_THROW(write_training_samples_csv(path, shape, s.leftCols(2), m), std::invalid_argument);
}

// A network with its own count of neurons along a sensory dimension keeps it through a file;
// one with N along every dimension writes no such line (its bytes are those of before).
TEST(HebbianIo, PerDimensionSensoryNeuronsRoundTrip) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd m(3000, 2), s(3000, 4);
  for (int r = 0; r < 3000; ++r) {
    m.row(r) << U(rng), U(rng);
    const double context = U(rng);
    s.row(r) << m(r, 0) * context, m(r, 1), m(r, 0) + m(r, 1), context;
  }
  HebbianConfig c;
  c.sensory_neurons = {10, 8, 6, 3};
  const HebbianNetwork net = fit_hebbian(c, s, m);
  const std::string path = temp_path("per_dim.ehb");
  save_hebbian(net, path);
  const HebbianNetwork back = load_hebbian(path);
  EXPECT_EQ(back.shape().config.sensory_neurons, c.sensory_neurons);
  EXPECT_EQ(back.weights().unscaled(), net.weights().unscaled());
  for (int r = 0; r < 100; ++r) ASSERT_EQ(back.predict(s.row(r).transpose()), net.predict(s.row(r).transpose()));
  std::string text = read_all(path);
  EXPECT_NE(text.find("\nsensory_neurons 10 8 6 3\n"), std::string::npos);
  // A count that disagrees with the stored centres, or with the dimensions, is named (the
  // checksum fixed, so only the value is wrong).
  const auto with_counts = [&](const std::string& counts) {
    std::string bytes = text;
    bytes.replace(bytes.find("sensory_neurons 10 8 6 3"), 24, "sensory_neurons " + counts);
    const std::size_t body = bytes.size() - 35;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes.data(), body)));
    bytes.replace(body + 18, 16, hex);
    return bytes;
  };
  write_all(path, with_counts("10 8 6 4"));
  expect_rejected(path, "'sensory_centres_3' has 3 values, expected 4");
  write_all(path, with_counts("10 8 6"));
  expect_rejected(path, "'sensory_neurons' has 3 values, expected 4");
  write_all(path, with_counts("10 8 6 x"));
  expect_rejected(path, "'sensory_neurons' has a bad integer 'x'");
  save_hebbian(trained(), path);
  text = read_all(path);
  EXPECT_EQ(text.find("sensory_neurons"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(HebbianIo, AFailedSaveLeavesNoTemporaryBehind) {
  const HebbianNetwork net = trained();
  // The network's name is taken by a folder that is not empty: the rename into place fails.
  const std::filesystem::path dir = temp_path("taken.ehn");
  std::filesystem::create_directories(dir / "inside");
  EXPECT_THROW(save_hebbian(net, dir.string()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(partial_path(dir))) << "the temporary was left behind";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace eyehand::learner
