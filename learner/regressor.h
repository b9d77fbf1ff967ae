// The common face of the pointing learners (ridge regression, MLP, ELM, static reservoir):
// fit on sample rows, predict sample rows. Also the small shared checks and the
// portable random draws they all use, so that one seed gives the same numbers everywhere.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::learner {

// A learned map from input rows to output rows. Units are whatever the caller's data
// carries (pixels, metres, radians); each learner scales its inputs internally with
// scalers fitted on the training set and returns outputs in the training targets' units.
class Regressor {
 public:
  virtual ~Regressor() = default;
  // inputs: N x p (rows = samples), targets: N x q. Throws std::invalid_argument on empty
  // data, mismatched row counts, or a NaN/infinite entry (the message names the row and
  // column). Refitting replaces the previous model. Deterministic from the config's seed.
  virtual void fit(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets) = 0;
  // inputs: M x p -> M x q. Throws std::logic_error before fit(), std::invalid_argument on
  // a wrong column count or a non-finite entry.
  virtual Eigen::MatrixXd predict(const Eigen::MatrixXd& inputs) const = 0;
  // Short stable identifier for reports: "ridge", "mlp", "elm", "src".
  virtual std::string name() const = 0;
  virtual bool fitted() const = 0;
};

// Throws std::invalid_argument "<who>: <what> row r column c is <value>" for the first
// non-finite entry.
inline void require_finite(const Eigen::MatrixXd& m, const std::string& who, const std::string& what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(m(r, c)))
        throw std::invalid_argument(who + ": " + what + " row " + std::to_string(r) + " column " +
                                    std::to_string(c) + " is " + std::to_string(m(r, c)));
}

// Checks a training set: non-empty, equal row counts, all entries finite.
inline void check_training_data(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                                const std::string& who) {
  if (inputs.rows() == 0 || inputs.cols() == 0)
    throw std::invalid_argument(who + ": no training inputs");
  if (targets.cols() == 0) throw std::invalid_argument(who + ": targets have no columns");
  if (inputs.rows() != targets.rows())
    throw std::invalid_argument(who + ": " + std::to_string(inputs.rows()) + " input rows but " +
                                std::to_string(targets.rows()) + " target rows");
  require_finite(inputs, who, "input");
  require_finite(targets, who, "target");
}

// Checks inputs given to predict() against the trained input dimension.
inline void check_prediction_inputs(const Eigen::MatrixXd& inputs, Eigen::Index expected_cols,
                                    bool fitted, const std::string& who) {
  if (!fitted) throw std::logic_error(who + ": predict() before fit()");
  if (inputs.cols() != expected_cols)
    throw std::invalid_argument(who + ": inputs have " + std::to_string(inputs.cols()) +
                                " columns, the model was trained on " + std::to_string(expected_cols));
  require_finite(inputs, who, "input");
}

// Uniform in [0, 1) from the generator's top 53 bits. Written out rather than using
// std::uniform_real_distribution, whose algorithm the standard leaves to the library.
inline double unit_uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

inline double uniform_between(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * unit_uniform(rng);
}

// Fisher-Yates shuffle with unit_uniform (std::shuffle's algorithm is library-defined).
template <class T>
void portable_shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    auto j = static_cast<std::size_t>(unit_uniform(rng) * static_cast<double>(i));
    if (j >= i) j = i - 1;
    std::swap(v[i - 1], v[j]);
  }
}

// Root-mean-square over all entries of (predicted - targets), in the targets' units.
// Throws std::invalid_argument on mismatched shapes or empty matrices.
inline double rms_error(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& targets) {
  if (predicted.rows() != targets.rows() || predicted.cols() != targets.cols() || targets.size() == 0)
    throw std::invalid_argument("rms_error: shapes differ or are empty");
  return std::sqrt((predicted - targets).squaredNorm() / static_cast<double>(targets.size()));
}

}  // namespace eyehand::learner
