// Where the neurons of one population dimension sit on the normalised axis [0, 1]:
// evenly spaced, or by histogram equalisation of the training samples (paper section IV.B),
// so that each neuron sees roughly the same share of the training data.
#pragma once

#include <string>
#include <vector>

namespace eyehand::learner {

enum class Allocation { uniform, histogram_equalised };

// "uniform" / "histogram_equalised". allocation_from_string throws std::invalid_argument
// naming the value when it is neither.
std::string to_string(Allocation allocation);
Allocation allocation_from_string(const std::string& name);

// Centre of neuron j is (j + 0.5) / n, j = 0 .. n-1. Throws std::invalid_argument if n < 1.
std::vector<double> uniform_centres(int n);

// Histogram bins per neuron: the paper counts samples in 10 N equal bins on [0, 1].
inline constexpr int kBinsPerNeuron = 10;

// Everything histogram equalisation computes for one dimension, kept so that a report can
// plot the histogram before and after equalisation.
struct Equalisation {
  std::vector<double> edges;     // n + 1 edges, e(0) = 0, non-decreasing
  std::vector<double> centres;   // n centres, centre j = (e(j) + e(j+1)) / 2
  std::vector<long> bin_counts;  // 10 n counts, bin i covers [i, i+1) / (10 n); 1.0 is in the last bin
  long total = 0;                // number of samples
};

// Histogram equalisation exactly as the paper (and SPEC 3) describes:
//   c(i) = samples in bin i of 10 N equal bins on [0, 1]; cdf(i) = sum_{b <= i} c(b) / total;
//   e(0) = 0; e(j) = upper edge (i + 1) / (10 N) of the first bin i with cdf(i) >= j / N,
//   1 <= j <= N; centre j = (e(j) + e(j+1)) / 2.
// The comparison cdf(i) >= j/N is done in integers (N * cumulative count >= j * total), so it is
// exact and e(N) always exists: it is the upper edge of the last non-empty bin, which is 1 for
// data min-max normalised to [0, 1] (its maximum sits in the last bin).
// Edge cases, all following the formula rather than patching it:
//   - empty bins are skipped by the cdf (they never satisfy the test first); edges never fall
//     inside a run of empty bins except at the run's end;
//   - a bin holding more than 1/N of the samples (for instance all samples in one bin, or
//     fewer samples than neurons) makes several edges coincide; the centres are then
//     repeated, non-decreasing, and such neurons simply share their tuning;
//   - samples must lie in [0, 1]: values within 1e-9 outside are clamped (rounding of the
//     scaler), anything further out, NaN or infinity throws std::invalid_argument naming the
//     sample index and value, as does an empty sample list or n < 1.
Equalisation histogram_equalise(const std::vector<double>& samples_in_01, int n);

// Just the centres of histogram_equalise (same rules, same throws).
std::vector<double> histogram_equalised_centres(const std::vector<double>& samples_in_01, int n);

// Counts of values in `bins` equal bins on [0, 1] (1.0 in the last bin); values outside are
// ignored. For plotting a histogram after equalisation, pass the values mapped through the
// equalised edges (see equalised_coordinate). Throws std::invalid_argument if bins < 1.
std::vector<long> histogram_01(const std::vector<double>& values, int bins);

// The equalising map y(x): piecewise linear through (e(j), j / N), so that the share of
// samples below y is about y. Used for the "after equalisation" histogram. x is clamped to
// [0, 1]; coinciding edges map to the upper level.
double equalised_coordinate(const Equalisation& eq, double x);

}  // namespace eyehand::learner
