// The Hebbian network of the two-stage hand-eye paper (section IV, SPEC 3): a D_s-dimensional
// sensory population (3-D, N^3 neurons) connected by weights W to a D_m-dimensional motor
// population (2-D, N^2 neurons). Both stages use this same network; only the signals differ.
//
//   ma = W pv + C pe;   dW = eta * ma * pv^T;   then every row of W (one motor neuron) is
//   renormalised to sum 1.   Recall: C = 0, population-vector read-out of ma.
//
// Model/state split: NetworkShape (config, neuron centres and spreads, the scalers between raw
// units and [0, 1]) is fixed once built; HebbianWeights is the state that training changes.
#pragma once

#include "learner/linear_scaler.h"
#include "learner/neuron_allocation.h"
#include "learner/population_code.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace eyehand::learner {

// How the motor activity is turned into a normalised motor command.
enum class Readout {
  population_vector,  // the paper: activity-weighted mean of all motor neuron centres
  local_peak,         // improvement: the same mean over the (2r+1)^D neighbourhood of the most active neuron
};
std::string to_string(Readout readout);
Readout readout_from_string(const std::string& name);  // throws std::invalid_argument naming the value

// Defaults are the paper's choices where it makes them (N = 10, histogram-equalised sensory
// neurons, evenly spread motor neurons, one epoch, population vector); sigma, eta and C are not
// given by the paper and come from the training-data sweep (hebbian_sweep.h), see the comments.
struct HebbianConfig {
  int neurons_per_dim = 10;   // N, the same for every dimension of both populations
  // Tuning spread of every neuron, in normalised units ([0, 1] is the training range). One
  // sigma for both populations, as in the paper. The three defaults below are the best of the
  // default sweep grid (hebbian_sweep.h) on a synthetic stage-1-like trajectory of 7,000 samples
  // (linear and nonlinear 3->2 maps agree): sigma = 0.35 neuron spacings; eta * C = 0.1, so a
  // fully active motor neuron moves 10 % of its weight row towards the current pattern.
  double sigma = 0.035;
  double eta = 0.01;              // learning rate (dimensionless)
  double training_weight = 10.0;  // C while training (dominates W pv ~ 1e-2); recall uses C = 0
  Allocation sensory_allocation = Allocation::histogram_equalised;
  Allocation motor_allocation = Allocation::uniform;
  std::uint64_t seed = 1;  // initial random weights
  int epochs = 1;          // passes over the training samples, in their given order
  // Improvement options, off by default (faithful to the paper):
  // sigma of neuron j along a dimension = sigma * N * (local spacing around j), so that wider
  // cells get wider tuning; identical to sigma for uniform neurons.
  bool sigma_follows_spacing = false;
  Readout readout = Readout::population_vector;
  int local_peak_radius = 1;  // neighbourhood half-width in neurons for Readout::local_peak
  // Relative 1-D factor below which a neuron's activity is dropped (see population_code.h):
  // exp(-4.5), the 3-sigma rule. A saved network keeps the cutoff it was trained with.
  double activity_cutoff = kDefaultActivityCutoff;
  // Ours, off by default: neurons along each sensory dimension, in place of N there (empty:
  // N along every one). A coarse population can then code a context beside fine signals,
  // e.g. stage 2's arm posture at the origin beside its pixel differences.
  std::vector<int> sensory_neurons;

  // The neurons along sensory dimension d: sensory_neurons[d], or N when that is empty.
  int sensory_neurons_along(std::size_t d) const { return sensory_neurons.empty() ? neurons_per_dim : sensory_neurons.at(d); }
  // Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;
};

// The fixed part of a network.
struct NetworkShape {
  HebbianConfig config;
  PopulationCode sensory;  // D_s dimensions, N^D_s neurons (columns of W)
  PopulationCode motor;    // D_m dimensions, N^D_m neurons (rows of W)
  LinearScaler sensory_scaler;  // raw sensory units -> [0, 1] over the training range
  LinearScaler motor_scaler;    // raw motor units (rad, or rad of change) -> [0, 1]

  // Builds the shape from training samples (rows = samples, raw units): the sensory scaler is
  // the per-column min-max of sensory_raw; the motor scaler is `motor_scaler` if given (e.g.
  // joint limits) or the min-max of motor_raw; centres per dimension by the configured
  // allocation on the normalised training samples. Motor samples outside a given motor range
  // are allowed (they drive the edge neurons) unless the motor allocation is histogram-equalised,
  // which needs them in range. Throws std::invalid_argument on a bad config, empty or mismatched
  // matrices, non-finite values, or (histogram equalisation) normalised samples outside [0, 1].
  static NetworkShape fit(const HebbianConfig& config, const Eigen::MatrixXd& sensory_raw,
                          const Eigen::MatrixXd& motor_raw,
                          const std::optional<LinearScaler>& motor_scaler = std::nullopt);
};

// Per-dimension neuron spreads for the config: all `sigma`, or following the local spacing of
// `centres` when config.sigma_follows_spacing (spacing floored at one histogram bin, 1/(10N)).
std::vector<double> neuron_sigmas(const HebbianConfig& config, const std::vector<double>& centres);

// The weights, stored as W(i, k) = scale(i) * S(i, k) so that the row renormalisation after an
// update is O(rows) (only the scale changes) and the update itself touches only the columns
// where pv is non-zero: O(rows * nnz(pv)) per update instead of O(rows * cols). S is stored
// sensory-major (column k of S, the weights of sensory neuron k to every motor neuron, is
// contiguous), so an update reads and writes nnz(pv) contiguous vectors of `rows` doubles.
class HebbianWeights {
 public:
  HebbianWeights() = default;
  // Random positive weights, uniform in (0, 1] from a mt19937_64 seeded with `seed`, each row
  // normalised to sum 1. Throws std::invalid_argument if rows or cols is not positive.
  static HebbianWeights random(int rows, int cols, std::uint64_t seed);
  // From stored parts (hebbian_io), `unscaled` in the sensory-major layout of unscaled(). Throws
  // std::invalid_argument naming the row (and weight) on sizes that do not match, non-finite or
  // negative entries, non-positive scales, a weight W(i, k) that is zero (all of a trained
  // network's weights are positive), or a row of W that does not sum to 1 within 1e-9.
  static HebbianWeights from_parts(int rows, int cols, std::vector<double> unscaled, std::vector<double> scale);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double operator()(int row, int col) const { return scale_[row] * unscaled_[std::size_t(col) * rows_ + row]; }
  Eigen::MatrixXd dense() const;  // W materialised, rows x cols
  Eigen::VectorXd row_sums() const;
  // S, sensory-major: S(i, k) = unscaled()[k * rows() + i].
  const std::vector<double>& unscaled() const { return unscaled_; }
  const std::vector<double>& scale() const { return scale_; }

  // ma = W pv (size rows). pv sparse. Throws std::invalid_argument on a pv index outside
  // [0, cols) or index and value lists of different lengths.
  void motor_activity(const SparseActivity& pv, Eigen::VectorXd& ma) const;
  // One Hebbian step: ma = W pv + C pe; W += eta ma pv^T; rows renormalised to 1. pe has
  // `rows` entries. Same throws as motor_activity, and on a pe of the wrong size.
  void update(const SparseActivity& pv, const Eigen::VectorXd& pe, double eta, double training_weight);

 private:
  void fold_row(int row);  // moves the scale into S for one row when it gets extreme
  void check_activity(const SparseActivity& pv, const char* caller) const;
  void motor_activity_unchecked(const SparseActivity& pv, Eigen::VectorXd& ma) const;
  int rows_ = 0, cols_ = 0;
  std::vector<double> unscaled_;  // S, sensory-major
  std::vector<double> scale_;     // per row
  std::vector<double> unscaled_row_sum_;  // sum_k S(i, k), kept in step with the updates
  // Scratch for update() (not state).
  Eigen::VectorXd ma_scratch_;
  std::vector<double> step_scratch_;
};

// Reference for tests and benchmarks: the same step on a dense W, literally as SPEC 3 writes it.
void dense_reference_update(Eigen::MatrixXd& weights, const Eigen::VectorXd& pv, const Eigen::VectorXd& pe,
                            double eta, double training_weight);

class HebbianNetwork {
 public:
  // A network with random normalised weights from shape.config.seed. Throws on a bad config.
  explicit HebbianNetwork(NetworkShape shape);
  // From stored weights (hebbian_io). Throws std::invalid_argument if sizes do not match.
  HebbianNetwork(NetworkShape shape, HebbianWeights weights, long updates);

  const NetworkShape& shape() const { return shape_; }
  const HebbianWeights& weights() const { return weights_; }
  long updates() const { return updates_; }

  // One online update from a raw sample (sensory raw units, motor raw units). Throws
  // std::invalid_argument on wrong sizes or non-finite values.
  void train_step(const Eigen::VectorXd& sensory_raw, const Eigen::VectorXd& motor_raw);
  // The same from normalised values.
  void train_step_normalised(const Eigen::VectorXd& sensory01, const Eigen::VectorXd& motor01);
  // One update per row, in row order, config.epochs times (or `epochs` if given).
  void train(const Eigen::MatrixXd& sensory_raw, const Eigen::MatrixXd& motor_raw,
             std::optional<int> epochs = std::nullopt);

  // Recall (C = 0): raw sensory -> raw motor. Throws std::invalid_argument on a wrong size or
  // non-finite input. Inputs outside the training range are allowed (the nearest neurons fire).
  Eigen::VectorXd predict(const Eigen::VectorXd& sensory_raw) const;
  Eigen::MatrixXd predict_rows(const Eigen::MatrixXd& sensory_raw) const;  // rows = samples
  // Normalised sensory in, normalised motor out.
  Eigen::VectorXd predict_normalised(const Eigen::VectorXd& sensory01) const;
  // ma = W pv for a normalised sensory input (motor neuron order as the motor PopulationCode).
  Eigen::VectorXd motor_activity_normalised(const Eigen::VectorXd& sensory01) const;
  // Read-out of a motor activity vector by the configured read-out (normalised units). Throws
  // std::invalid_argument on a wrong size, std::runtime_error if the activity sums to zero.
  Eigen::VectorXd read_out(const Eigen::VectorXd& motor_activity) const;

 private:
  NetworkShape shape_;
  HebbianWeights weights_;
  long updates_ = 0;
  // Scratch reused by train_step (not part of the state).
  SparseActivity pv_scratch_, pe_scratch_;
  Eigen::VectorXd pe_dense_scratch_;
};

// NetworkShape::fit + train: what the protocols call on collected samples.
HebbianNetwork fit_hebbian(const HebbianConfig& config, const Eigen::MatrixXd& sensory_raw,
                           const Eigen::MatrixXd& motor_raw,
                           const std::optional<LinearScaler>& motor_scaler = std::nullopt);

}  // namespace eyehand::learner
