#include "learner/hebbian_network.h"

#include "learner/hebbian_sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>

namespace eyehand::learner {
namespace {

// --- synthetic data: a stage-1-like trajectory and two known 3 <- 2 maps -------------------
// Trajectory like the paper's stage 1: joint 0 at constant speed, joint 1 at a random speed,
// each reversing at its bounds. Motor raw in rad.
inline Eigen::MatrixXd trajectory(int n, unsigned seed) {
  const double lo0 = -0.7, hi0 = 0.8, lo1 = 0.8, hi1 = 1.65;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(0.002, 0.03);
  Eigen::MatrixXd m(n, 2);
  double a = lo0, b = lo1, da = 0.0123, db = speed(rng);
  for (int t = 0; t < n; ++t) {
    m(t, 0) = a; m(t, 1) = b;
    a += da; b += db;
    if (a > hi0) { a = 2 * hi0 - a; da = -da; }
    if (a < lo0) { a = 2 * lo0 - a; da = -da; }
    if (t % 25 == 0) db = std::copysign(speed(rng), db);
    if (b > hi1) { b = 2 * hi1 - b; db = -db; }
    if (b < lo1) { b = 2 * lo1 - b; db = -db; }
  }
  return m;
}
inline Eigen::MatrixXd linear_map(const Eigen::MatrixXd& m) {
  Eigen::Matrix<double, 3, 2> A; A << 1.0, 0.3, -0.4, 0.8, 0.5, 0.5;
  Eigen::MatrixXd s = m * A.transpose();
  s.rowwise() += Eigen::RowVector3d(0.1, -0.2, 2.0);
  return s;
}
// A smooth nonlinear map whose Jacobian keeps both joints visible everywhere on the trajectory:
// curved (sin, square, exp) but neither folded nor flat.
inline Eigen::MatrixXd nonlinear_map(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd s(m.rows(), 3);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    const double a = m(r, 0), b = m(r, 1);
    s(r, 0) = std::sin(1.2 * a) + 0.3 * b;
    s(r, 1) = b + 0.4 * a * a;
    s(r, 2) = std::exp(0.5 * a) * std::cos(0.6 * b);
  }
  return s;
}

Eigen::RowVectorXd rmse_normalised(const HebbianNetwork& net, const Eigen::MatrixXd& s, const Eigen::MatrixXd& m) {
  const Eigen::MatrixXd e = net.predict_rows(s) - m;
  const Eigen::RowVectorXd range = net.shape().motor_scaler.in_max().transpose() - net.shape().motor_scaler.in_min().transpose();
  return (e.array().square().colwise().mean().sqrt() / range.array()).matrix();
}

// --- per-dimension sensory neurons (ours) ---------------------------------------------------
// Stage 2's difficulty in miniature: the same joint change moves the signals differently
// depending on a context (the arm's posture), here a rotation by up to +-80 deg. Without the
// context the network must average the maps; a coarse context population separates them.
struct ContextData {
  Eigen::MatrixXd signals, with_context, motor;
};
ContextData context_dependent(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  ContextData d{Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 4), Eigen::MatrixXd(n, 2)};
  for (int r = 0; r < n; ++r) {
    const double m0 = U(rng), m1 = U(rng), context = U(rng), a = context * 80.0 * M_PI / 180.0;
    d.motor.row(r) << m0, m1;
    d.signals.row(r) << std::cos(a) * m0 - std::sin(a) * m1, std::sin(a) * m0 + std::cos(a) * m1, 0.5 * (m0 + m1);
    d.with_context.row(r) << d.signals.row(r), context;
  }
  return d;
}

TEST(HebbianNetwork, ACoarseContextPopulationLearnsAMapThatDependsOnIt) {
  const ContextData train = context_dependent(20000, 5), test = context_dependent(2000, 6);
  HebbianConfig plain;
  plain.sigma = 0.05;
  HebbianConfig with_context = plain;
  with_context.sensory_neurons = {10, 10, 10, 5};
  const HebbianNetwork a = fit_hebbian(plain, train.signals, train.motor);
  const HebbianNetwork b = fit_hebbian(with_context, train.with_context, train.motor);
  EXPECT_EQ(b.shape().sensory.neurons(3), 5);
  EXPECT_EQ(b.shape().sensory.size(), 5000);
  EXPECT_EQ(b.shape().motor.size(), 100);
  const Eigen::RowVectorXd ea = rmse_normalised(a, test.signals, test.motor);
  const Eigen::RowVectorXd eb = rmse_normalised(b, test.with_context, test.motor);
  std::printf("normalised RMSE without context %.3f / %.3f, with %.3f / %.3f\n", ea[0], ea[1], eb[0], eb[1]);
  EXPECT_LT(eb.maxCoeff(), 0.6 * ea.minCoeff());
}

TEST(HebbianConfig, SensoryNeuronsAreCheckedPerDimension) {
  HebbianConfig c;
  c.sensory_neurons = {10, 1, 10};
  try {
    c.validate();
    ADD_FAILURE() << "1 neuron accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensory_neurons[1]"), std::string::npos) << e.what();
  }
  c.sensory_neurons = {10, 10};  // two for three sensory dimensions
  const ContextData d = context_dependent(200, 1);
  try {
    (void)NetworkShape::fit(c, d.signals, d.motor);
    ADD_FAILURE() << "a mismatched sensory_neurons accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensory_neurons names 2 dimensions"), std::string::npos) << e.what();
  }
}

// --- config ----------------------------------------------------------------------------------

TEST(HebbianConfig, DefaultsAreValidAndBadFieldsAreNamed) {
  EXPECT_NO_THROW(HebbianConfig{}.validate());
  auto expect_named = [](HebbianConfig c, const std::string& field) {
    try {
      c.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  HebbianConfig c;
  c.neurons_per_dim = 1;
  expect_named(c, "neurons_per_dim");
  c = {};
  c.sigma = 0;
  expect_named(c, "sigma");
  c = {};
  c.eta = std::nan("");
  expect_named(c, "eta");
  c = {};
  c.training_weight = -1;
  expect_named(c, "training_weight");
  c = {};
  c.epochs = 0;
  expect_named(c, "epochs");
  c = {};
  c.local_peak_radius = -1;
  expect_named(c, "local_peak_radius");
  c = {};
  c.activity_cutoff = 1.5;
  expect_named(c, "activity_cutoff");
  EXPECT_EQ(readout_from_string("local_peak"), Readout::local_peak);
  EXPECT_THROW(readout_from_string("peak"), std::invalid_argument);
}

// --- the update ------------------------------------------------------------------------------

TEST(HebbianWeights, SparseLazyUpdateEqualsDenseReferenceAndRowsSumToOne) {
  const PopulationCode sensory = PopulationCode::isotropic({uniform_centres(10), uniform_centres(10), uniform_centres(10)}, 0.035);
  const PopulationCode motor = PopulationCode::isotropic({uniform_centres(10), uniform_centres(10)}, 0.035);
  HebbianWeights fast = HebbianWeights::random(100, 1000, 7);
  Eigen::MatrixXd dense = fast.dense();
  EXPECT_LT((dense.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int t = 0; t < 1500; ++t) {
    const Eigen::Vector3d s(U(rng), U(rng), U(rng));
    const Eigen::Vector2d m(U(rng), U(rng));
    const SparseActivity pv = sensory.encode(s);
    const Eigen::VectorXd pe = motor.encode(m).dense(100);
    fast.update(pv, pe, 0.05, 10.0);  // a larger eta than the default, to move W a lot
    dense_reference_update(dense, sensory.encode_dense(s), motor.encode_dense(m), 0.05, 10.0);
    ASSERT_LT((fast.row_sums().array() - 1.0).abs().maxCoeff(), 1e-12) << "after update " << t;
    if (t % 100 == 99) {
      ASSERT_LT((fast.dense() - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.maxCoeff()) << t;
    }
  }
  // Recall agrees too.
  Eigen::VectorXd ma;
  const Eigen::Vector3d probe(0.3, 0.6, 0.2);
  fast.motor_activity(sensory.encode(probe), ma);
  EXPECT_LT((ma - dense * sensory.encode_dense(probe)).cwiseAbs().maxCoeff(), 1e-12 * ma.maxCoeff());
}

// The 3-sigma truncation against SPEC 3's untruncated Gaussians, on what matters: the learned
// map. Reference: the dense update on untruncated activities, for training and for recall.
TEST(HebbianNetwork, TruncatedActivitiesLearnTheSameMapAsUntruncatedOnes) {
  const Eigen::MatrixXd m = trajectory(3000, 1), s = nonlinear_map(m);
  const Eigen::MatrixXd mt = trajectory(400, 99), st = nonlinear_map(mt);
  const HebbianConfig c;
  const HebbianNetwork net = fit_hebbian(c, s, m);  // truncated (the default)
  const NetworkShape& shape = net.shape();
  Eigen::MatrixXd dense = HebbianWeights::random(shape.motor.size(), shape.sensory.size(), c.seed).dense();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    dense_reference_update(dense, shape.sensory.encode_untruncated(shape.sensory_scaler.transform(s.row(r).transpose())),
                           shape.motor.encode_untruncated(shape.motor_scaler.transform(m.row(r).transpose())), c.eta,
                           c.training_weight);
  double largest = 0.0, sq_truncated = 0.0, sq_full = 0.0;
  for (Eigen::Index r = 0; r < mt.rows(); ++r) {
    const Eigen::VectorXd s01 = shape.sensory_scaler.transform(st.row(r).transpose());
    const Eigen::VectorXd truth = shape.motor_scaler.transform(mt.row(r).transpose());
    const Eigen::VectorXd a = net.predict_normalised(s01);
    const Eigen::VectorXd b = net.read_out(dense * shape.sensory.encode_untruncated(s01));
    largest = std::max(largest, (a - b).cwiseAbs().maxCoeff());
    sq_truncated += (a - truth).squaredNorm();
    sq_full += (b - truth).squaredNorm();
  }
  const double rmse_truncated = std::sqrt(sq_truncated / (2.0 * mt.rows()));
  const double rmse_full = std::sqrt(sq_full / (2.0 * mt.rows()));
  std::printf("truncated vs untruncated: largest read-out difference %.4f, RMSE %.4f vs %.4f (normalised)\n", largest,
              rmse_truncated, rmse_full);
  // Motor neurons are 0.1 apart: the two networks' answers differ by a small part of that
  // everywhere (measured 0.002), and the truncated one is no less accurate.
  EXPECT_LT(largest, 0.005);
  EXPECT_LT(rmse_truncated, rmse_full * 1.05);
}

TEST(HebbianWeights, ScaleFoldingKeepsTheWeights) {
  // A huge eta * C makes the row scales shrink by ~1e3 per update, forcing folds.
  const PopulationCode sensory = PopulationCode::isotropic({uniform_centres(4), uniform_centres(4), uniform_centres(4)}, 0.1);
  const PopulationCode motor = PopulationCode::isotropic({uniform_centres(3), uniform_centres(3)}, 0.1);
  HebbianWeights fast = HebbianWeights::random(9, 64, 3);
  Eigen::MatrixXd dense = fast.dense();
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d s(0.1 + 0.004 * t, 0.5, 0.9 - 0.004 * t);
    const Eigen::Vector2d m(0.2 + 0.003 * t, 0.7);
    fast.update(sensory.encode(s), motor.encode(m).dense(9), 1000.0, 10.0);
    dense_reference_update(dense, sensory.encode_dense(s), motor.encode_dense(m), 1000.0, 10.0);
  }
  EXPECT_LT((fast.dense() - dense).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((fast.row_sums().array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(HebbianNetwork, SameSeedGivesIdenticalWeightsAndDifferentSeedDoesNot) {
  const Eigen::MatrixXd m = trajectory(600, 1), s = linear_map(m);
  HebbianConfig c;
  const HebbianNetwork a = fit_hebbian(c, s, m), b = fit_hebbian(c, s, m);
  EXPECT_EQ(a.weights().unscaled(), b.weights().unscaled());
  EXPECT_EQ(a.weights().scale(), b.weights().scale());
  c.seed = 2;
  const HebbianNetwork d = fit_hebbian(c, s, m);
  EXPECT_NE(a.weights().unscaled(), d.weights().unscaled());
  EXPECT_EQ(a.updates(), 600);
}

TEST(HebbianNetwork, RowsSumToOneAfterEveryTrainingStep) {
  const Eigen::MatrixXd m = trajectory(300, 4), s = nonlinear_map(m);
  HebbianNetwork net(NetworkShape::fit(HebbianConfig{}, s, m));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    net.train_step(s.row(r).transpose(), m.row(r).transpose());
    ASSERT_LT((net.weights().row_sums().array() - 1.0).abs().maxCoeff(), 1e-12) << r;
  }
}

// --- learning known maps -----------------------------------------------------------------------
// Tolerance: the motor neurons are 0.1 apart (normalised); reading out exactly at neuron centres
// would give an RMSE of 0.1 / sqrt(12) = 0.029 for uniformly spread targets, and the population
// vector interpolates between neurons, so a working network is near or below that. We require
// RMSE <= 0.045 normalised (less than half a neuron spacing) on held-out poses per output, and
// far better than the 0.29 RMSE of always answering the middle.
constexpr double kLearnedTolerance = 0.045;

void expect_learns(Eigen::MatrixXd (*map)(const Eigen::MatrixXd&), Allocation allocation, const char* what) {
  const Eigen::MatrixXd m = trajectory(7000, 1), s = map(m);
  const Eigen::MatrixXd mt = trajectory(1500, 99), st = map(mt);  // a different trajectory
  HebbianConfig c;
  c.sensory_allocation = allocation;
  const HebbianNetwork net = fit_hebbian(c, s, m);
  const Eigen::RowVectorXd rmse = rmse_normalised(net, st, mt);
  ::testing::Test::RecordProperty(std::string(what) + "_rmse", std::to_string(rmse[0]) + " " + std::to_string(rmse[1]));
  std::printf("%s: held-out RMSE (normalised) %.4f %.4f\n", what, rmse[0], rmse[1]);
  EXPECT_LT(rmse[0], kLearnedTolerance) << what;
  EXPECT_LT(rmse[1], kLearnedTolerance) << what;
  // Untrained (random weights) is far worse: the learning is what helps.
  const HebbianNetwork untrained(NetworkShape::fit(c, s, m));
  EXPECT_GT(rmse_normalised(untrained, st, mt).minCoeff(), 0.15) << what;
}

TEST(HebbianNetwork, LearnsAKnownLinearMap) {
  expect_learns(&linear_map, Allocation::histogram_equalised, "linear_he");
  expect_learns(&linear_map, Allocation::uniform, "linear_uniform");
}

TEST(HebbianNetwork, LearnsAKnownNonlinearMap) {
  expect_learns(&nonlinear_map, Allocation::histogram_equalised, "nonlinear_he");
  expect_learns(&nonlinear_map, Allocation::uniform, "nonlinear_uniform");
}

TEST(HebbianNetwork, ImprovementOptionsRunAndStayAccurate) {
  const Eigen::MatrixXd m = trajectory(7000, 1), s = nonlinear_map(m);
  const Eigen::MatrixXd mt = trajectory(1500, 99), st = nonlinear_map(mt);
  HebbianConfig c;
  c.readout = Readout::local_peak;
  EXPECT_LT(rmse_normalised(fit_hebbian(c, s, m), st, mt).maxCoeff(), kLearnedTolerance);
  c = {};
  c.sigma_follows_spacing = true;
  const HebbianNetwork net = fit_hebbian(c, s, m);
  EXPECT_LT(rmse_normalised(net, st, mt).maxCoeff(), kLearnedTolerance);
  // Sigmas follow the histogram-equalised spacing: not all equal.
  const auto& sig = net.shape().sensory.sigmas(0);
  EXPECT_NE(*std::min_element(sig.begin(), sig.end()), *std::max_element(sig.begin(), sig.end()));
}

TEST(HebbianNetwork, ShapeFollowsTheTrainingData) {
  const Eigen::MatrixXd m = trajectory(2000, 1), s = nonlinear_map(m);
  const NetworkShape shape = NetworkShape::fit(HebbianConfig{}, s, m);
  EXPECT_EQ(shape.sensory.size(), 1000);
  EXPECT_EQ(shape.motor.size(), 100);
  EXPECT_TRUE(shape.sensory_scaler.in_min().isApprox(s.colwise().minCoeff().transpose()));
  EXPECT_EQ(shape.motor.centres(0), uniform_centres(10));
  EXPECT_NE(shape.sensory.centres(0), uniform_centres(10));  // equalised
  // Given joint ranges win over the data's min-max.
  const LinearScaler joints = LinearScaler::from_range(Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 2));
  EXPECT_EQ(NetworkShape::fit(HebbianConfig{}, s, m, joints).motor_scaler.in_min(), joints.in_min());
  EXPECT_THROW(NetworkShape::fit(HebbianConfig{}, s, m.topRows(10)), std::invalid_argument);
  Eigen::MatrixXd bad = s;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(NetworkShape::fit(HebbianConfig{}, bad, m), std::invalid_argument);
}

TEST(HebbianWeights, BadArgumentsThrowInsteadOfCorruptingMemory) {
  HebbianWeights w = HebbianWeights::random(4, 8, 1);
  Eigen::VectorXd ma;
  SparseActivity pv{{3, 8}, {0.5, 0.5}};  // 8 is past the last of 8 columns
  EXPECT_THROW(w.motor_activity(pv, ma), std::invalid_argument);
  EXPECT_THROW(w.update(pv, Eigen::VectorXd::Zero(4), 0.01, 10.0), std::invalid_argument);
  pv = {{3}, {0.5, 0.5}};
  EXPECT_THROW(w.motor_activity(pv, ma), std::invalid_argument);
  pv = {{3}, {1.0}};
  EXPECT_THROW(w.update(pv, Eigen::VectorXd::Zero(5), 0.01, 10.0), std::invalid_argument);
  EXPECT_THROW(HebbianWeights::random(0, 8, 1), std::invalid_argument);
  const Eigen::MatrixXd m = trajectory(500, 1), s = linear_map(m);
  const HebbianNetwork net = fit_hebbian(HebbianConfig{}, s, m);
  EXPECT_THROW(net.read_out(Eigen::VectorXd::Ones(7)), std::invalid_argument);
  EXPECT_THROW(net.read_out(Eigen::VectorXd::Zero(100)), std::runtime_error);  // no activity to read out
}

TEST(HebbianNetwork, PredictRejectsBadInputAndAcceptsFarInput) {
  const Eigen::MatrixXd m = trajectory(500, 1), s = linear_map(m);
  const HebbianNetwork net = fit_hebbian(HebbianConfig{}, s, m);
  EXPECT_THROW(net.predict(Eigen::Vector2d(0, 0)), std::invalid_argument);
  EXPECT_THROW(net.predict(Eigen::Vector3d(0, std::nan(""), 0)), std::invalid_argument);
  const Eigen::VectorXd far = net.predict(Eigen::Vector3d(1e6, -1e6, 1e6));
  EXPECT_TRUE(far.allFinite());
}

// --- the sweep -------------------------------------------------------------------------------

TEST(HebbianSweep, PicksTheBestRowAndUsesOnlyTheGrid) {
  const Eigen::MatrixXd m = trajectory(1200, 1), s = linear_map(m);
  SweepOptions o;
  o.grid.sigma = {0.035, 0.3};  // 0.3 (three neuron spacings) blurs the read-out badly
  o.grid.eta = {0.01};
  o.grid.training_weight = {10.0};
  o.block_length = 100;
  std::size_t calls = 0;
  const SweepResult r = sweep_hebbian(HebbianConfig{}, s, m, o, std::nullopt, [&](std::size_t, std::size_t) { ++calls; });
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(calls, 2u * o.folds);
  EXPECT_EQ(r.best, 0u);
  EXPECT_DOUBLE_EQ(r.best_config.sigma, 0.035);
  EXPECT_LT(r.rows[0].score, r.rows[1].score);
  EXPECT_EQ(r.rows[0].rmse_raw.size(), 2u);
  o.folds = 1;
  EXPECT_THROW(sweep_hebbian(HebbianConfig{}, s, m, o), std::invalid_argument);
  o.folds = 3;
  o.grid.eta = {};
  EXPECT_THROW(sweep_hebbian(HebbianConfig{}, s, m, o), std::invalid_argument);
}

// The grid points run on threads; what comes out is the serial sweep's to the bit, and the
// progress calls count up one at a time to the total.
TEST(HebbianSweep, ThreadsGiveTheSerialResultExactly) {
  const Eigen::MatrixXd m = trajectory(1500, 3), s = linear_map(m);
  SweepOptions o;
  o.grid.sigma = {0.035, 0.05, 0.075};
  o.grid.eta = {0.01, 0.1};
  o.grid.training_weight = {1.0, 10.0};
  o.threads = 1;
  const SweepResult serial = sweep_hebbian(HebbianConfig{}, s, m, o);
  for (int threads : {2, 5, 0}) {
    o.threads = threads;
    std::vector<std::size_t> seen;
    std::size_t reported_total = 0;
    const SweepResult r = sweep_hebbian(HebbianConfig{}, s, m, o, std::nullopt, [&](std::size_t done, std::size_t total) {
      seen.push_back(done);
      reported_total = total;
    });
    ASSERT_EQ(r.rows.size(), serial.rows.size());
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      EXPECT_EQ(r.rows[i].sigma, serial.rows[i].sigma);
      EXPECT_EQ(r.rows[i].eta, serial.rows[i].eta);
      EXPECT_EQ(r.rows[i].training_weight, serial.rows[i].training_weight);
      EXPECT_EQ(r.rows[i].rmse_raw, serial.rows[i].rmse_raw) << "row " << i << ", " << threads << " threads";
      EXPECT_EQ(r.rows[i].score, serial.rows[i].score) << "row " << i;
    }
    EXPECT_EQ(r.best, serial.best);
    EXPECT_EQ(reported_total, serial.rows.size() * o.folds);
    std::vector<std::size_t> counting(reported_total);
    std::iota(counting.begin(), counting.end(), 1);
    EXPECT_EQ(seen, counting);
  }
  o.threads = -1;
  EXPECT_THROW(sweep_hebbian(HebbianConfig{}, s, m, o), std::invalid_argument);
}

}  // namespace
}  // namespace eyehand::learner
