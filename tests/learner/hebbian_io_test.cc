#include "learner/hebbian_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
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

TEST(HebbianIo, BrokenFilesAreRejectedNamingTheFileAndTheProblem) {
  expect_rejected(kFixtures + "wrong_version.ehb", "unsupported version 'v2'");
  expect_rejected(kFixtures + "truncated.ehb", "truncated");
  expect_rejected(kFixtures + "corrupt_checksum.ehb", "checksum");
  expect_rejected(kFixtures + "mismatched_shape.ehb", "weights are 5 x 8");
  expect_rejected(kFixtures + "bad_field.ehb", "'sigma'");
  expect_rejected(kFixtures + "not_hebbian.ehb", "not an eyehand-hebbian file");
  expect_rejected(kFixtures + "does_not_exist.ehb", "cannot open");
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

}  // namespace
}  // namespace eyehand::learner
