// A population of neurons on a D-dimensional grid (N_d neurons along dimension d) with
// Gaussian tuning, and its activity for an input, normalised so that all activity sums to 1
// (paper section IV.A, SPEC 3).
//
// With an isotropic Gaussian the D-dimensional tuning is a product of 1-D factors, so the
// normalised activity is the outer product of the normalised 1-D activities. Almost all of it
// is near zero, so it is kept sparse: along each dimension only neurons whose factor is at least
// `cutoff` times the largest factor of that dimension are kept. The default cutoff 1e-14 keeps
// neurons within sqrt(2 ln 1e14) = 8.0 sigma of the input along each dimension; every dropped
// 1-D factor is below 1e-14 of the largest, so the sparse activity equals the dense computation
// to 1e-12 of its largest value (tested). With N = 10 and sigma = 0.035 that is ~115 of the
// 1000 sensory neurons (~5 per dimension).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace eyehand::learner {

// Sparse, normalised activity: flat neuron indices (ascending) and their activities (sum 1).
struct SparseActivity {
  std::vector<int> index;
  std::vector<double> value;
  std::size_t nonzeros() const { return index.size(); }
};

inline constexpr double kDefaultActivityCutoff = 1e-14;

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
  // Dense reference: every neuron's exp(-|c - x|^2 / (2 sigma^2)), normalised to sum 1, computed
  // in log space relative to the largest term. Same throws.
  Eigen::VectorXd encode_dense(const Eigen::VectorXd& x) const;

 private:
  void check_input(const Eigen::VectorXd& x) const;
  void factors_into(int d, double x, std::vector<double>& f) const;
  std::vector<std::vector<double>> centres_, sigmas_;
  std::vector<int> strides_;
  int size_ = 0;
  double cutoff_ = kDefaultActivityCutoff;
};

}  // namespace eyehand::learner
