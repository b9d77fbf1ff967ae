// A population of neurons on a D-dimensional grid (N_d neurons along dimension d) with
// Gaussian tuning, and its activity for an input, normalised so that all activity sums to 1
// (paper section IV.A, SPEC 3).
//
// With an isotropic Gaussian the D-dimensional tuning is a product of 1-D factors, so the
// normalised activity is the outer product of the normalised 1-D activities. Almost all of it
// is near zero, so it is truncated and kept sparse: along each dimension only neurons whose
// factor is at least `cutoff` times the largest factor of that dimension are kept, and the kept
// activity is renormalised to sum 1. In distances: neuron j is kept along d when
// z_j^2 <= z_nearest^2 + 2 ln(1 / cutoff), z = (x - c) / sigma. The default cutoff exp(-4.5)
// is the 3-sigma rule: for an input on a neuron centre, exactly the neurons within 3 sigma.
// It drops at most about 1 % of a dimension's activity inside the training range (tested
// against the untruncated Gaussian) and makes training an order of magnitude faster: with
// N = 10 and sigma = 0.035 at most 3 neurons per dimension are active, 27 of the 1000 sensory
// and 9 of the 100 motor neurons (a cutoff of 1e-14, 8 sigma, kept ~115 sensory neurons).
// Inputs far outside the range still activate the nearest neuron(s): the rule is relative.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace eyehand::learner {

// Sparse, normalised activity: flat neuron indices (ascending) and their activities (sum 1).
struct SparseActivity {
  std::vector<int> index;
  std::vector<double> value;
  std::size_t nonzeros() const { return index.size(); }
  // The same activity as a dense vector of `size` entries (for reference computations).
  Eigen::VectorXd dense(int size) const {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(size);
    for (std::size_t k = 0; k < index.size(); ++k) d[index[k]] = value[k];
    return d;
  }
};

// exp(-3^2 / 2), the 3-sigma truncation (the double nearest to it; a test checks).
inline constexpr double kDefaultActivityCutoff = 0.011108996538242306;

class PopulationCode {
 public:
  PopulationCode() = default;
  // centres[d][j]: normalised centre of neuron j along dimension d (any order, usually
  // ascending); sigmas[d][j]: its tuning spread along d, in the same normalised units (> 0).
  // Flat index = ((j_0 * N_1 + j_1) * N_2 + j_2) ... (last dimension fastest).
  // cutoff in (0, 1): relative 1-D factor below which a neuron is dropped from the sparse
  // activity. Throws std::invalid_argument on empty dimensions, size mismatch, non-finite
  // values, sigma <= 0 or a cutoff outside (0, 1).
  PopulationCode(std::vector<std::vector<double>> centres, std::vector<std::vector<double>> sigmas,
                 double cutoff = kDefaultActivityCutoff);
  // Same spread sigma for every neuron.
  static PopulationCode isotropic(std::vector<std::vector<double>> centres, double sigma,
                                  double cutoff = kDefaultActivityCutoff);

  int dimensions() const { return static_cast<int>(centres_.size()); }
  int size() const { return size_; }
  int neurons(int d) const { return static_cast<int>(centres_[d].size()); }
  const std::vector<double>& centres(int d) const { return centres_[d]; }
  const std::vector<double>& sigmas(int d) const { return sigmas_[d]; }
  double cutoff() const { return cutoff_; }
  // Centre of a flat neuron index along dimension d.
  double centre_of(int flat, int d) const;

  // Normalised 1-D activity along dimension d for coordinate x (sums to 1). Computed relative
  // to the largest factor, so an input far outside the range still gives a finite activity
  // concentrated on the nearest neuron(s) - never 0/0. Throws std::invalid_argument on NaN.
  std::vector<double> factors(int d, double x) const;

  // Sparse normalised activity for a normalised input x (size D). Throws std::invalid_argument
  // on a wrong size or non-finite input.
  SparseActivity encode(const Eigen::VectorXd& x) const;
  void encode(const Eigen::VectorXd& x, SparseActivity& out) const;  // reuses out's storage
  // Dense reference for encode(): the same truncation rule, applied neuron by neuron over the
  // whole grid in D-dimensional log space, normalised over the kept neurons. Same throws.
  Eigen::VectorXd encode_dense(const Eigen::VectorXd& x) const;
  // The untruncated Gaussian of SPEC 3: every neuron's exp(-|c - x|^2 / (2 sigma^2)), normalised
  // to sum 1, computed in log space relative to the largest term. Same throws.
  Eigen::VectorXd encode_untruncated(const Eigen::VectorXd& x) const;

 private:
  void check_input(const Eigen::VectorXd& x) const;
  void factors_into(int d, double x, std::vector<double>& f) const;
  std::vector<std::vector<double>> centres_, sigmas_;
  std::vector<int> strides_;
  int size_ = 0;
  double cutoff_ = kDefaultActivityCutoff;
  double log_cutoff_ = 0.0;  // log(cutoff_), computed once
};

}  // namespace eyehand::learner
