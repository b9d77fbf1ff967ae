#include "learner/population_code.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace eyehand::learner {

PopulationCode::PopulationCode(std::vector<std::vector<double>> centres, std::vector<std::vector<double>> sigmas,
                               double cutoff)
    : centres_(std::move(centres)), sigmas_(std::move(sigmas)), cutoff_(cutoff) {
  if (centres_.empty()) throw std::invalid_argument("PopulationCode: no dimensions");
  if (sigmas_.size() != centres_.size())
    throw std::invalid_argument("PopulationCode: centres and sigmas have different dimension counts");
  if (!(cutoff_ > 0.0 && cutoff_ < 1.0))
    throw std::invalid_argument("PopulationCode: cutoff must be in (0, 1), got " + std::to_string(cutoff_));
  const int dims = static_cast<int>(centres_.size());
  strides_.assign(dims, 1);
  long total = 1;
  for (int d = dims - 1; d >= 0; --d) {
    const auto& c = centres_[d];
    const auto& s = sigmas_[d];
    if (c.empty()) throw std::invalid_argument("PopulationCode: dimension " + std::to_string(d) + " has no neurons");
    if (s.size() != c.size())
      throw std::invalid_argument("PopulationCode: dimension " + std::to_string(d) + " has " + std::to_string(c.size()) +
                                  " centres but " + std::to_string(s.size()) + " sigmas");
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (!std::isfinite(c[j]))
        throw std::invalid_argument("PopulationCode: centre " + std::to_string(j) + " of dimension " + std::to_string(d) +
                                    " is not finite");
      if (!(std::isfinite(s[j]) && s[j] > 0.0))
        throw std::invalid_argument("PopulationCode: sigma " + std::to_string(j) + " of dimension " + std::to_string(d) +
                                    " must be finite and > 0, got " + std::to_string(s[j]));
    }
    strides_[d] = static_cast<int>(total);
    total *= static_cast<long>(c.size());
    if (total > std::numeric_limits<int>::max() / 2) throw std::invalid_argument("PopulationCode: too many neurons");
  }
  size_ = static_cast<int>(total);
}

PopulationCode PopulationCode::isotropic(std::vector<std::vector<double>> centres, double sigma, double cutoff) {
  std::vector<std::vector<double>> sigmas;
  for (const auto& c : centres) sigmas.emplace_back(c.size(), sigma);
  return PopulationCode(std::move(centres), std::move(sigmas), cutoff);
}

double PopulationCode::centre_of(int flat, int d) const {
  return centres_[d][(flat / strides_[d]) % static_cast<int>(centres_[d].size())];
}

std::vector<double> PopulationCode::factors(int d, double x) const {
  std::vector<double> f;
  factors_into(d, x, f);
  return f;
}

void PopulationCode::factors_into(int d, double x, std::vector<double>& f) const {
  if (std::isnan(x)) throw std::invalid_argument("PopulationCode: input along dimension " + std::to_string(d) + " is NaN");
  const auto& c = centres_[d];
  const auto& s = sigmas_[d];
  const int n = static_cast<int>(c.size());
  f.resize(n);
  // Log-factors relative to the largest: the nearest neuron gets exp(0) = 1, so the sum is >= 1.
  double best = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    const double z = (x - c[j]) / s[j];
    f[j] = -0.5 * z * z;
    best = std::max(best, f[j]);
  }
  double sum = 0.0;
  for (int j = 0; j < n; ++j) sum += (f[j] = std::exp(f[j] - best));
  for (int j = 0; j < n; ++j) f[j] /= sum;
}

void PopulationCode::check_input(const Eigen::VectorXd& x) const {
  if (x.size() != dimensions())
    throw std::invalid_argument("PopulationCode: input has " + std::to_string(x.size()) + " values, population has " +
                                std::to_string(dimensions()) + " dimensions");
  for (Eigen::Index d = 0; d < x.size(); ++d)
    if (!std::isfinite(x[d])) {
      std::ostringstream msg;
      msg << "PopulationCode: input along dimension " << d << " is not finite (" << x[d] << ")";
      throw std::invalid_argument(msg.str());
    }
}

SparseActivity PopulationCode::encode(const Eigen::VectorXd& x) const {
  SparseActivity out;
  encode(x, out);
  return out;
}

void PopulationCode::encode(const Eigen::VectorXd& x, SparseActivity& out) const {
  check_input(x);
  const int dims = dimensions();
  // Per dimension: the kept neurons (factor >= cutoff * max) and their renormalised factors.
  // Renormalising after the cut keeps the sum exactly 1 (up to rounding); the change is within
  // the dropped mass.
  thread_local std::vector<std::vector<int>> kept_index;
  thread_local std::vector<std::vector<double>> kept_value;
  kept_index.resize(dims);
  kept_value.resize(dims);
  // Only neurons within the cutoff get an exp(): log-factor - best >= log(cutoff).
  const double log_cutoff = std::log(cutoff_);
  std::size_t count = 1;
  for (int d = 0; d < dims; ++d) {
    if (std::isnan(x[d])) throw std::invalid_argument("PopulationCode: input along dimension " + std::to_string(d) + " is NaN");
    const auto& c = centres_[d];
    const auto& s = sigmas_[d];
    auto& ki = kept_index[d];
    auto& kv = kept_value[d];
    ki.clear();
    kv.clear();
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double z = (x[d] - c[j]) / s[j];
      best = std::max(best, -0.5 * z * z);
    }
    double sum = 0.0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double z = (x[d] - c[j]) / s[j];
      const double rel = -0.5 * z * z - best;
      if (rel >= log_cutoff) {
        ki.push_back(static_cast<int>(j));
        kv.push_back(std::exp(rel));
        sum += kv.back();
      }
    }
    for (double& v : kv) v /= sum;
    count *= ki.size();
  }
  out.index.resize(count);
  out.value.resize(count);
  // Outer product, last dimension fastest, so indices come out ascending.
  std::vector<std::size_t> pos(dims, 0);
  for (std::size_t k = 0; k < count; ++k) {
    int flat = 0;
    double v = 1.0;
    for (int d = 0; d < dims; ++d) {
      flat += kept_index[d][pos[d]] * strides_[d];
      v *= kept_value[d][pos[d]];
    }
    out.index[k] = flat;
    out.value[k] = v;
    for (int d = dims - 1; d >= 0; --d) {
      if (++pos[d] < kept_index[d].size()) break;
      pos[d] = 0;
    }
  }
}

Eigen::VectorXd PopulationCode::encode_dense(const Eigen::VectorXd& x) const {
  check_input(x);
  Eigen::VectorXd log_act(size_);
  for (int flat = 0; flat < size_; ++flat) {
    double e = 0.0;
    for (int d = 0; d < dimensions(); ++d) {
      const int j = (flat / strides_[d]) % neurons(d);
      const double z = (x[d] - centres_[d][j]) / sigmas_[d][j];
      e -= 0.5 * z * z;
    }
    log_act[flat] = e;
  }
  Eigen::VectorXd act = (log_act.array() - log_act.maxCoeff()).exp();
  return act / act.sum();
}

}  // namespace eyehand::learner
