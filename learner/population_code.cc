#include "learner/population_code.h"

#include "learner/portable_math.h"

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
  log_cutoff_ = portable_log(cutoff_);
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
  for (int j = 0; j < n; ++j) sum += (f[j] = portable_exp(f[j] - best));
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

namespace {

// Per-thread working memory of encode(), so that an encode allocates nothing once warm.
struct Scratch {
  std::vector<double> log_factor, kept_value;
  std::vector<int> kept_index;
};

}  // namespace

void PopulationCode::encode(const Eigen::VectorXd& x, SparseActivity& out) const {
  check_input(x);
  // Per dimension: the kept neurons (factor >= cutoff * max) and their renormalised factors,
  // multiplied into the outer product built so far. Renormalising after the cut keeps the sum
  // exactly 1 (up to rounding); the change is within the dropped mass.
  thread_local Scratch scratch_of_thread;
  Scratch& scratch = scratch_of_thread;  // one thread-local look-up per call
  std::vector<double>& log_factor = scratch.log_factor;
  std::vector<double>& kept_value = scratch.kept_value;
  std::vector<int>& kept_index = scratch.kept_index;
  out.index.assign(1, 0);
  out.value.assign(1, 1.0);
  for (int d = 0; d < dimensions(); ++d) {
    const double* c = centres_[d].data();
    const double* s = sigmas_[d].data();
    const std::size_t n = centres_[d].size();
    log_factor.resize(n);
    double* q = log_factor.data();
    const double xd = x[d];
    for (std::size_t j = 0; j < n; ++j) {  // vectorises: no reduction in this loop
      const double z = (xd - c[j]) / s[j];
      q[j] = -0.5 * z * z;
    }
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) best = std::max(best, q[j]);
    // Only neurons within the cutoff get an exp(): log-factor - best >= log(cutoff); the
    // nearest neuron's is exp(0) = 1 exactly.
    kept_index.clear();
    kept_value.clear();
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double rel = q[j] - best;
      if (rel >= log_cutoff_) {
        kept_index.push_back(static_cast<int>(j) * strides_[d]);
        kept_value.push_back(rel == 0.0 ? 1.0 : portable_exp(rel));
        sum += kept_value.back();
      }
    }
    for (double& v : kept_value) v /= sum;
    // Outer product in place, from the back: entry a of the product so far becomes entries
    // a * k .. a * k + k - 1, so the flat indices stay ascending (last dimension fastest).
    const std::size_t m = out.index.size(), k = kept_index.size();
    out.index.resize(m * k);
    out.value.resize(m * k);
    for (std::size_t a = m; a-- > 0;) {
      const int base_index = out.index[a];
      const double base_value = out.value[a];
      for (std::size_t b = k; b-- > 0;) {
        out.index[a * k + b] = base_index + kept_index[b];
        out.value[a * k + b] = base_value * kept_value[b];
      }
    }
  }
}

Eigen::VectorXd PopulationCode::encode_dense(const Eigen::VectorXd& x) const {
  check_input(x);
  const int dims = dimensions();
  // Largest log-factor along each dimension (the nearest neuron's): the truncation's reference.
  std::vector<double> best(dims, -std::numeric_limits<double>::infinity());
  for (int d = 0; d < dims; ++d)
    for (int j = 0; j < neurons(d); ++j) {
      const double z = (x[d] - centres_[d][j]) / sigmas_[d][j];
      best[d] = std::max(best[d], -0.5 * z * z);
    }
  const double log_cutoff = log_cutoff_;
  Eigen::VectorXd act = Eigen::VectorXd::Zero(size_);
  for (int flat = 0; flat < size_; ++flat) {
    double e = 0.0;
    bool kept = true;
    for (int d = 0; d < dims; ++d) {
      const int j = (flat / strides_[d]) % neurons(d);
      const double z = (x[d] - centres_[d][j]) / sigmas_[d][j];
      const double rel = -0.5 * z * z - best[d];
      kept = kept && rel >= log_cutoff;
      e += rel;
    }
    if (kept) act[flat] = portable_exp(e);
  }
  return act / act.sum();
}

Eigen::VectorXd PopulationCode::encode_untruncated(const Eigen::VectorXd& x) const {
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
  Eigen::VectorXd act = (log_act.array() - log_act.maxCoeff()).unaryExpr([](double v) { return portable_exp(v); });
  return act / act.sum();
}

}  // namespace eyehand::learner
