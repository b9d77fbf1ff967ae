#include "learner/hebbian_network.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eyehand::learner {

namespace {

// A row's scale shrinks by 1 / (1 + eta ma) per update; before it can underflow it is folded
// into S. Far from both ends of the double range, so folding is rare and exact enough.
constexpr double kFoldBelow = 1e-150;

// How far from 1 a stored row of W may sum: training keeps rows within ~1e-13 of 1 (tested),
// so anything further off was not written by save_hebbian.
constexpr double kRowSumTolerance = 1e-9;

template <typename T>
std::string str(const T& v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

[[noreturn]] void bad_field(const std::string& field, const std::string& value, const std::string& why) {
  throw std::invalid_argument("HebbianConfig." + field + " = " + value + ": " + why);
}

void check_samples(const Eigen::MatrixXd& m, const char* name) {
  if (m.rows() == 0 || m.cols() == 0) throw std::invalid_argument(std::string(name) + ": no samples");
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(m(r, c)))
        throw std::invalid_argument(std::string(name) + ": sample " + std::to_string(r) + " column " +
                                    std::to_string(c) + " is not finite");
}

std::vector<double> column(const Eigen::MatrixXd& m, Eigen::Index c) {
  std::vector<double> v(m.rows());
  for (Eigen::Index r = 0; r < m.rows(); ++r) v[r] = m(r, c);
  return v;
}

}  // namespace

std::string to_string(Readout readout) {
  switch (readout) {
    case Readout::population_vector: return "population_vector";
    case Readout::local_peak: return "local_peak";
  }
  return "unknown";
}

Readout readout_from_string(const std::string& name) {
  if (name == "population_vector") return Readout::population_vector;
  if (name == "local_peak") return Readout::local_peak;
  throw std::invalid_argument("readout: expected 'population_vector' or 'local_peak', got '" + name + "'");
}

void HebbianConfig::validate() const {
  if (neurons_per_dim < 2 || neurons_per_dim > 40)
    bad_field("neurons_per_dim", str(neurons_per_dim), "must be in [2, 40]");
  if (!(std::isfinite(sigma) && sigma > 0.0 && sigma <= 1.0)) bad_field("sigma", str(sigma), "must be in (0, 1]");
  if (!(std::isfinite(eta) && eta > 0.0)) bad_field("eta", str(eta), "must be finite and > 0");
  if (!(std::isfinite(training_weight) && training_weight >= 0.0))
    bad_field("training_weight", str(training_weight), "must be finite and >= 0");
  if (epochs < 1) bad_field("epochs", str(epochs), "must be >= 1");
  for (std::size_t d = 0; d < sensory_neurons.size(); ++d)
    if (sensory_neurons[d] < 2 || sensory_neurons[d] > 40)
      bad_field("sensory_neurons[" + std::to_string(d) + "]", str(sensory_neurons[d]), "must be in [2, 40]");
  if (local_peak_radius < 0) bad_field("local_peak_radius", str(local_peak_radius), "must be >= 0");
  if (!(activity_cutoff > 0.0 && activity_cutoff < 1.0))
    bad_field("activity_cutoff", str(activity_cutoff), "must be in (0, 1)");
  if (sensory_allocation != Allocation::uniform && sensory_allocation != Allocation::histogram_equalised)
    bad_field("sensory_allocation", str(static_cast<int>(sensory_allocation)), "unknown allocation");
  if (motor_allocation != Allocation::uniform && motor_allocation != Allocation::histogram_equalised)
    bad_field("motor_allocation", str(static_cast<int>(motor_allocation)), "unknown allocation");
  if (readout != Readout::population_vector && readout != Readout::local_peak)
    bad_field("readout", str(static_cast<int>(readout)), "unknown read-out");
}

std::vector<double> neuron_sigmas(const HebbianConfig& config, const std::vector<double>& centres) {
  const int n = static_cast<int>(centres.size());
  std::vector<double> s(n, config.sigma);
  if (!config.sigma_follows_spacing || n < 2) return s;
  const double floor_spacing = 1.0 / (kBinsPerNeuron * n);
  for (int j = 0; j < n; ++j) {
    double spacing;
    if (j == 0) spacing = centres[1] - centres[0];
    else if (j == n - 1) spacing = centres[n - 1] - centres[n - 2];
    else spacing = 0.5 * (centres[j + 1] - centres[j - 1]);
    s[j] = config.sigma * n * std::max(std::abs(spacing), floor_spacing);
  }
  return s;
}

NetworkShape NetworkShape::fit(const HebbianConfig& config, const Eigen::MatrixXd& sensory_raw,
                               const Eigen::MatrixXd& motor_raw, const std::optional<LinearScaler>& motor_scaler) {
  config.validate();
  check_samples(sensory_raw, "NetworkShape::fit sensory");
  check_samples(motor_raw, "NetworkShape::fit motor");
  if (sensory_raw.rows() != motor_raw.rows())
    throw std::invalid_argument("NetworkShape::fit: " + std::to_string(sensory_raw.rows()) + " sensory samples but " +
                                std::to_string(motor_raw.rows()) + " motor samples");
  NetworkShape shape;
  shape.config = config;
  shape.sensory_scaler = LinearScaler::fit(sensory_raw);
  if (motor_scaler) {
    if (motor_scaler->dimension() != motor_raw.cols())
      throw std::invalid_argument("NetworkShape::fit: motor scaler has " + std::to_string(motor_scaler->dimension()) +
                                  " dimensions, motor samples have " + std::to_string(motor_raw.cols()));
    shape.motor_scaler = *motor_scaler;
  } else {
    shape.motor_scaler = LinearScaler::fit(motor_raw);
  }
  const Eigen::MatrixXd s01 = shape.sensory_scaler.transform_rows(sensory_raw);
  const Eigen::MatrixXd m01 = shape.motor_scaler.transform_rows(motor_raw);
  if (!config.sensory_neurons.empty() && static_cast<Eigen::Index>(config.sensory_neurons.size()) != sensory_raw.cols())
    throw std::invalid_argument("NetworkShape::fit: sensory_neurons names " + std::to_string(config.sensory_neurons.size()) +
                                " dimensions, the sensory samples have " + std::to_string(sensory_raw.cols()));

  auto allocate = [&](const Eigen::MatrixXd& data, Allocation allocation, const char* which) {
    const bool sensory = std::string(which) == "sensory";
    std::vector<std::vector<double>> centres, sigmas;
    for (Eigen::Index d = 0; d < data.cols(); ++d) {
      const int n = sensory ? config.sensory_neurons_along(d) : config.neurons_per_dim;
      std::vector<double> c;
      if (allocation == Allocation::uniform) {
        c = uniform_centres(n);
      } else {
        try {
          c = histogram_equalised_centres(column(data, d), n);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string("NetworkShape::fit ") + which + " dimension " + std::to_string(d) +
                                      ": " + e.what());
        }
      }
      sigmas.push_back(neuron_sigmas(config, c));
      centres.push_back(std::move(c));
    }
    return PopulationCode(std::move(centres), std::move(sigmas), config.activity_cutoff);
  };
  shape.sensory = allocate(s01, config.sensory_allocation, "sensory");
  shape.motor = allocate(m01, config.motor_allocation, "motor");
  return shape;
}

// ---------------------------------------------------------------------------------------------
// Weights

HebbianWeights HebbianWeights::random(int rows, int cols, std::uint64_t seed) {
  if (rows <= 0 || cols <= 0)
    throw std::invalid_argument("HebbianWeights::random: rows and cols must be > 0, got " + std::to_string(rows) +
                                " x " + std::to_string(cols));
  HebbianWeights w;
  w.rows_ = rows;
  w.cols_ = cols;
  w.unscaled_.resize(std::size_t(rows) * cols);
  w.scale_.resize(rows);
  w.unscaled_row_sum_.resize(rows);
  std::mt19937_64 rng(seed);
  // (0, 1]: 1 - U[0, 1) never gives 0, so every weight is strictly positive and M > 0 at recall.
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // Drawn row by row (motor neuron by motor neuron), stored sensory-major.
  for (int i = 0; i < rows; ++i) {
    double sum = 0.0;
    for (int k = 0; k < cols; ++k) sum += (w.unscaled_[std::size_t(k) * rows + i] = 1.0 - uniform(rng));
    w.unscaled_row_sum_[i] = sum;
    w.scale_[i] = 1.0 / sum;
  }
  return w;
}

HebbianWeights HebbianWeights::from_parts(int rows, int cols, std::vector<double> unscaled, std::vector<double> scale) {
  if (rows <= 0 || cols <= 0) throw std::invalid_argument("HebbianWeights: rows and cols must be > 0");
  if (unscaled.size() != std::size_t(rows) * cols)
    throw std::invalid_argument("HebbianWeights: " + std::to_string(unscaled.size()) + " weights for a " +
                                std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
  if (scale.size() != std::size_t(rows))
    throw std::invalid_argument("HebbianWeights: " + std::to_string(scale.size()) + " row scales for " +
                                std::to_string(rows) + " rows");
  // The invariants of every weight matrix this class makes: W(i, k) = scale(i) S(i, k) finite
  // and strictly positive (random weights in (0, 1], updates only add to them) and every row of W
  // summing to 1. A matrix without them is not a trained network: a row or column of zeros
  // leaves motor neurons, or whole inputs, without any activity at recall.
  HebbianWeights w;
  w.rows_ = rows;
  w.cols_ = cols;
  w.unscaled_row_sum_.assign(rows, 0.0);
  const auto where = [](int i, int k) { return "weight (" + std::to_string(i) + ", " + std::to_string(k) + ")"; };
  for (int i = 0; i < rows; ++i) {
    if (!(std::isfinite(scale[i]) && scale[i] > 0.0))
      throw std::invalid_argument("HebbianWeights: row " + std::to_string(i) + " scale " + str(scale[i]) +
                                  " is not finite and positive");
    int zeros = 0;
    for (int k = 0; k < cols; ++k) {
      const double v = unscaled[std::size_t(k) * rows + i];
      if (!(std::isfinite(v) && v >= 0.0))
        throw std::invalid_argument("HebbianWeights: " + where(i, k) + " = " + str(v) + " is not finite and non-negative");
      zeros += !(scale[i] * v > 0.0);
      w.unscaled_row_sum_[i] += v;
    }
    if (zeros == cols)
      throw std::invalid_argument("HebbianWeights: every weight of row " + std::to_string(i) +
                                  " is zero; a trained network's weights are all positive");
    if (zeros > 0)
      throw std::invalid_argument("HebbianWeights: row " + std::to_string(i) + " has " + std::to_string(zeros) +
                                  " zero weight(s); a trained network's weights are all positive");
    const double row_sum = scale[i] * w.unscaled_row_sum_[i];
    if (!(std::abs(row_sum - 1.0) <= kRowSumTolerance))
      throw std::invalid_argument("HebbianWeights: row " + std::to_string(i) + " sums to " + str(row_sum) +
                                  ", not 1 (rows are renormalised after every update)");
  }
  w.unscaled_ = std::move(unscaled);
  w.scale_ = std::move(scale);
  return w;
}

Eigen::MatrixXd HebbianWeights::dense() const {
  Eigen::MatrixXd m(rows_, cols_);
  for (int i = 0; i < rows_; ++i)
    for (int k = 0; k < cols_; ++k) m(i, k) = (*this)(i, k);
  return m;
}

Eigen::VectorXd HebbianWeights::row_sums() const {
  Eigen::VectorXd s(rows_);
  for (int i = 0; i < rows_; ++i) {
    double sum = 0.0;
    for (int k = 0; k < cols_; ++k) sum += unscaled_[std::size_t(k) * rows_ + i];
    s[i] = scale_[i] * sum;
  }
  return s;
}

namespace {

// The hot loops run over 100-long contiguous vectors (one sensory neuron's weights to every
// motor neuron). They are compiled twice, for AVX2 and for the x86-64 baseline, and picked at
// load time; the AVX2 clone excludes FMA, and the whole library is built with -ffp-contract=off
// (learner/CMakeLists.txt), so neither clone fuses a multiply with an add: both do the same IEEE
// operations on each element, only on wider registers, and the same binary trains the same
// weights on every x86-64 CPU. (A former FMA clone made the weights depend on the CPU.)
// tests/learner/hebbian_determinism_test.cc checks the bits against a scalar reference.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define EYEHAND_WIDE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define EYEHAND_WIDE_CLONES
#endif

// acc[0..n) += a * x[0..n)
EYEHAND_WIDE_CLONES void axpy(double* __restrict acc, double a, const double* __restrict x, int n) {
  for (int i = 0; i < n; ++i) acc[i] += a * x[i];
}

// step = eta (ma + c pe) / scale; row_sum += step * pv_sum (see HebbianWeights::update).
EYEHAND_WIDE_CLONES void hebbian_steps(double* __restrict step, double* __restrict row_sum, const double* __restrict ma,
                                       const double* __restrict pe, const double* __restrict scale, double eta,
                                       double c, double pv_sum, int n) {
  for (int i = 0; i < n; ++i) {
    const double activity = ma[i] + c * pe[i];
    step[i] = eta * activity / scale[i];
    row_sum[i] += step[i] * pv_sum;
  }
}

// out = 1 / in, elementwise.
EYEHAND_WIDE_CLONES void reciprocals(double* __restrict out, const double* __restrict in, int n) {
  for (int i = 0; i < n; ++i) out[i] = 1.0 / in[i];
}

// out[i] = sum_k pv_k S(i, index_k), summed in k order from 0 (the same bits as one axpy per
// column into a zeroed out), 8 rows at a time so the partial sums stay in registers.
EYEHAND_WIDE_CLONES void weighted_column_sum(double* __restrict out, const double* __restrict S, int rows, const SparseActivity& pv) {
  constexpr int kBlock = 8;
  const std::size_t nnz = pv.index.size();
  int i0 = 0;
  for (; i0 + kBlock <= rows; i0 += kBlock) {
    double acc[kBlock] = {};
    for (std::size_t k = 0; k < nnz; ++k) {
      const double a = pv.value[k];
      const double* column = S + std::size_t(pv.index[k]) * rows + i0;
      for (int t = 0; t < kBlock; ++t) acc[t] += a * column[t];
    }
    for (int t = 0; t < kBlock; ++t) out[i0 + t] = acc[t];
  }
  for (int i = i0; i < rows; ++i) {
    double acc = 0.0;
    for (std::size_t k = 0; k < nnz; ++k) acc += pv.value[k] * S[std::size_t(pv.index[k]) * rows + i];
    out[i] = acc;
  }
}

}  // namespace

void HebbianWeights::check_activity(const SparseActivity& pv, const char* caller) const {
  if (pv.index.size() != pv.value.size())
    throw std::invalid_argument(std::string(caller) + ": pv has " + std::to_string(pv.index.size()) + " indices but " +
                                std::to_string(pv.value.size()) + " values");
  for (int k : pv.index)
    if (k < 0 || k >= cols_)
      throw std::invalid_argument(std::string(caller) + ": pv index " + std::to_string(k) + " outside [0, " +
                                  std::to_string(cols_) + ")");
}

void HebbianWeights::motor_activity(const SparseActivity& pv, Eigen::VectorXd& ma) const {
  check_activity(pv, "HebbianWeights::motor_activity");
  motor_activity_unchecked(pv, ma);
}

void HebbianWeights::motor_activity_unchecked(const SparseActivity& pv, Eigen::VectorXd& ma) const {
  ma.resize(rows_);
  weighted_column_sum(ma.data(), unscaled_.data(), rows_, pv);  // S pv
  for (int i = 0; i < rows_; ++i) ma[i] *= scale_[i];
}

void HebbianWeights::update(const SparseActivity& pv, const Eigen::VectorXd& pe, double eta, double training_weight) {
  if (pe.size() != rows_)
    throw std::invalid_argument("HebbianWeights::update: pe has " + std::to_string(pe.size()) + " entries for " +
                                std::to_string(rows_) + " rows");
  check_activity(pv, "HebbianWeights::update");
  motor_activity_unchecked(pv, ma_scratch_);
  double pv_sum = 0.0;
  for (double v : pv.value) pv_sum += v;
  // W(i, .) += eta ma(i) pv  <=>  S(i, .) += step(i) pv with step(i) = eta ma(i) / scale(i); the
  // new row sum of W is scale(i) * (old S row sum + step(i) * sum pv), so renormalising every
  // row is just scale(i) = 1 / new S row sum: O(rows), not O(rows * cols).
  step_scratch_.resize(rows_);
  hebbian_steps(step_scratch_.data(), unscaled_row_sum_.data(), ma_scratch_.data(), pe.data(), scale_.data(), eta,
                training_weight, pv_sum, rows_);
  for (std::size_t k = 0; k < pv.index.size(); ++k)
    axpy(unscaled_.data() + std::size_t(pv.index[k]) * rows_, pv.value[k], step_scratch_.data(), rows_);
  // Folding is rare: checked in a loop of its own, so that the divisions vectorise.
  reciprocals(scale_.data(), unscaled_row_sum_.data(), rows_);
  for (int i = 0; i < rows_; ++i)
    if (scale_[i] < kFoldBelow) fold_row(i);
}

void HebbianWeights::fold_row(int row) {
  double sum = 0.0;
  for (int k = 0; k < cols_; ++k) sum += (unscaled_[std::size_t(k) * rows_ + row] *= scale_[row]);
  unscaled_row_sum_[row] = sum;
  scale_[row] = 1.0 / sum;
}

void dense_reference_update(Eigen::MatrixXd& weights, const Eigen::VectorXd& pv, const Eigen::VectorXd& pe,
                            double eta, double training_weight) {
  const Eigen::VectorXd ma = weights * pv + training_weight * pe;
  weights += eta * ma * pv.transpose();
  for (Eigen::Index i = 0; i < weights.rows(); ++i) weights.row(i) /= weights.row(i).sum();
}

// ---------------------------------------------------------------------------------------------
// Network

HebbianNetwork::HebbianNetwork(NetworkShape shape)
    : shape_(std::move(shape)) {
  shape_.config.validate();
  weights_ = HebbianWeights::random(shape_.motor.size(), shape_.sensory.size(), shape_.config.seed);
}

HebbianNetwork::HebbianNetwork(NetworkShape shape, HebbianWeights weights, long updates)
    : shape_(std::move(shape)), weights_(std::move(weights)), updates_(updates) {
  shape_.config.validate();
  if (weights_.rows() != shape_.motor.size() || weights_.cols() != shape_.sensory.size())
    throw std::invalid_argument("HebbianNetwork: weights are " + std::to_string(weights_.rows()) + " x " +
                                std::to_string(weights_.cols()) + " but the populations need " +
                                std::to_string(shape_.motor.size()) + " x " + std::to_string(shape_.sensory.size()));
}

void HebbianNetwork::train_step(const Eigen::VectorXd& sensory_raw, const Eigen::VectorXd& motor_raw) {
  if (sensory_raw.size() != shape_.sensory.dimensions() || motor_raw.size() != shape_.motor.dimensions())
    throw std::invalid_argument("HebbianNetwork::train_step: sample sizes " + std::to_string(sensory_raw.size()) + "/" +
                                std::to_string(motor_raw.size()) + " do not match the network's " +
                                std::to_string(shape_.sensory.dimensions()) + "/" +
                                std::to_string(shape_.motor.dimensions()));
  train_step_normalised(shape_.sensory_scaler.transform(sensory_raw), shape_.motor_scaler.transform(motor_raw));
}

void HebbianNetwork::train_step_normalised(const Eigen::VectorXd& sensory01, const Eigen::VectorXd& motor01) {
  shape_.sensory.encode(sensory01, pv_scratch_);
  shape_.motor.encode(motor01, pe_scratch_);
  pe_dense_scratch_.setZero(shape_.motor.size());
  for (std::size_t k = 0; k < pe_scratch_.index.size(); ++k) pe_dense_scratch_[pe_scratch_.index[k]] = pe_scratch_.value[k];
  weights_.update(pv_scratch_, pe_dense_scratch_, shape_.config.eta, shape_.config.training_weight);
  ++updates_;
}

void HebbianNetwork::train(const Eigen::MatrixXd& sensory_raw, const Eigen::MatrixXd& motor_raw,
                           std::optional<int> epochs) {
  if (sensory_raw.rows() != motor_raw.rows())
    throw std::invalid_argument("HebbianNetwork::train: " + std::to_string(sensory_raw.rows()) +
                                " sensory samples but " + std::to_string(motor_raw.rows()) + " motor samples");
  const int passes = epochs.value_or(shape_.config.epochs);
  if (passes < 1) throw std::invalid_argument("HebbianNetwork::train: epochs must be >= 1, got " + std::to_string(passes));
  for (int e = 0; e < passes; ++e)
    for (Eigen::Index r = 0; r < sensory_raw.rows(); ++r)
      train_step(sensory_raw.row(r).transpose(), motor_raw.row(r).transpose());
}

Eigen::VectorXd HebbianNetwork::motor_activity_normalised(const Eigen::VectorXd& sensory01) const {
  thread_local SparseActivity pv;
  shape_.sensory.encode(sensory01, pv);
  Eigen::VectorXd ma;
  weights_.motor_activity(pv, ma);
  return ma;
}

Eigen::VectorXd HebbianNetwork::read_out(const Eigen::VectorXd& ma) const {
  const PopulationCode& motor = shape_.motor;
  if (ma.size() != motor.size())
    throw std::invalid_argument("HebbianNetwork::read_out: " + std::to_string(ma.size()) + " motor activities for " +
                                std::to_string(motor.size()) + " motor neurons");
  const int dims = motor.dimensions();
  Eigen::VectorXd command = Eigen::VectorXd::Zero(dims);
  double mass = 0.0;
  auto accumulate = [&](int flat) {
    mass += ma[flat];
    for (int d = 0; d < dims; ++d) command[d] += motor.centre_of(flat, d) * ma[flat];
  };
  if (shape_.config.readout == Readout::population_vector) {
    for (int flat = 0; flat < motor.size(); ++flat) accumulate(flat);
  } else {
    Eigen::Index peak = 0;
    ma.maxCoeff(&peak);
    // Neighbourhood of the peak: neurons whose grid index differs by at most r in every dimension.
    std::vector<int> peak_index(dims), stride(dims, 1);
    for (int d = dims - 1, s = 1; d >= 0; --d) {
      stride[d] = s;
      s *= motor.neurons(d);
    }
    for (int d = 0; d < dims; ++d) peak_index[d] = (static_cast<int>(peak) / stride[d]) % motor.neurons(d);
    const int r = shape_.config.local_peak_radius;
    for (int flat = 0; flat < motor.size(); ++flat) {
      bool inside = true;
      for (int d = 0; d < dims && inside; ++d)
        inside = std::abs((flat / stride[d]) % motor.neurons(d) - peak_index[d]) <= r;
      if (inside) accumulate(flat);
    }
  }
  // Every weight is positive and pv sums to 1, so the mass is positive unless a loaded network's
  // weights are so small that W pv underflows: a property of the input, so an error, not a crash.
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw std::runtime_error("HebbianNetwork::read_out: the motor activity sums to " + str(mass) +
                             ", so no motor command can be read out (weights too small or not finite)");
  return command / mass;
}

Eigen::VectorXd HebbianNetwork::predict_normalised(const Eigen::VectorXd& sensory01) const {
  return read_out(motor_activity_normalised(sensory01));
}

Eigen::VectorXd HebbianNetwork::predict(const Eigen::VectorXd& sensory_raw) const {
  if (sensory_raw.size() != shape_.sensory.dimensions())
    throw std::invalid_argument("HebbianNetwork::predict: input has " + std::to_string(sensory_raw.size()) +
                                " values, the network takes " + std::to_string(shape_.sensory.dimensions()));
  if (!sensory_raw.allFinite()) throw std::invalid_argument("HebbianNetwork::predict: input is not finite");
  return shape_.motor_scaler.inverse(predict_normalised(shape_.sensory_scaler.transform(sensory_raw)));
}

Eigen::MatrixXd HebbianNetwork::predict_rows(const Eigen::MatrixXd& sensory_raw) const {
  Eigen::MatrixXd out(sensory_raw.rows(), shape_.motor.dimensions());
  for (Eigen::Index r = 0; r < sensory_raw.rows(); ++r) out.row(r) = predict(sensory_raw.row(r).transpose()).transpose();
  return out;
}

HebbianNetwork fit_hebbian(const HebbianConfig& config, const Eigen::MatrixXd& sensory_raw,
                           const Eigen::MatrixXd& motor_raw, const std::optional<LinearScaler>& motor_scaler) {
  HebbianNetwork net(NetworkShape::fit(config, sensory_raw, motor_raw, motor_scaler));
  net.train(sensory_raw, motor_raw);
  return net;
}

}  // namespace eyehand::learner
