#include "learner/neuron_allocation.h"

#include "learner/invariant.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace eyehand::learner {

namespace {

constexpr double kClampTolerance = 1e-9;

void require_neurons(int n, const char* where) {
  if (n < 1) throw std::invalid_argument(std::string(where) + ": neuron count n must be >= 1, got " + std::to_string(n));
}

int bin_of(double x, int bins) {
  const int b = static_cast<int>(std::floor(x * bins));
  return std::clamp(b, 0, bins - 1);  // x = 1 belongs to the last bin
}

}  // namespace

std::string to_string(Allocation allocation) {
  switch (allocation) {
    case Allocation::uniform: return "uniform";
    case Allocation::histogram_equalised: return "histogram_equalised";
  }
  return "unknown";
}

Allocation allocation_from_string(const std::string& name) {
  if (name == "uniform") return Allocation::uniform;
  if (name == "histogram_equalised") return Allocation::histogram_equalised;
  throw std::invalid_argument("allocation: expected 'uniform' or 'histogram_equalised', got '" + name + "'");
}

std::vector<double> uniform_centres(int n) {
  require_neurons(n, "uniform_centres");
  std::vector<double> c(n);
  for (int j = 0; j < n; ++j) c[j] = (j + 0.5) / n;
  return c;
}

Equalisation histogram_equalise(const std::vector<double>& samples_in_01, int n) {
  require_neurons(n, "histogram_equalise");
  if (samples_in_01.empty()) throw std::invalid_argument("histogram_equalise: no samples");
  const int bins = kBinsPerNeuron * n;
  Equalisation eq;
  eq.bin_counts.assign(bins, 0);
  for (std::size_t s = 0; s < samples_in_01.size(); ++s) {
    double x = samples_in_01[s];
    if (!std::isfinite(x) || x < -kClampTolerance || x > 1.0 + kClampTolerance) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "histogram_equalise: sample " << s << " = " << x << " is outside [0, 1]";
      throw std::invalid_argument(msg.str());
    }
    x = std::clamp(x, 0.0, 1.0);
    ++eq.bin_counts[bin_of(x, bins)];
  }
  eq.total = static_cast<long>(samples_in_01.size());

  eq.edges.assign(n + 1, 0.0);
  std::int64_t cumulative = 0;
  int j = 1;  // next edge to place
  for (int i = 0; i < bins && j <= n; ++i) {
    cumulative += eq.bin_counts[i];
    // cdf(i) >= j / N  <=>  N * cumulative >= j * total (exact in integers); one bin may pass
    // several levels at once, giving coinciding edges.
    while (j <= n && static_cast<std::int64_t>(n) * cumulative >= static_cast<std::int64_t>(j) * eq.total) {
      eq.edges[j] = static_cast<double>(i + 1) / bins;
      ++j;
    }
  }
  // Invariant: the last bin carries cumulative == total, so every level j <= N was reached.
  EYEHAND_LEARNER_INVARIANT(j == n + 1);

  eq.centres.resize(n);
  for (int k = 0; k < n; ++k) eq.centres[k] = 0.5 * (eq.edges[k] + eq.edges[k + 1]);
  return eq;
}

std::vector<double> histogram_equalised_centres(const std::vector<double>& samples_in_01, int n) {
  return histogram_equalise(samples_in_01, n).centres;
}

std::vector<long> histogram_01(const std::vector<double>& values, int bins) {
  if (bins < 1) throw std::invalid_argument("histogram_01: bins must be >= 1, got " + std::to_string(bins));
  std::vector<long> counts(bins, 0);
  for (double x : values)
    if (std::isfinite(x) && x >= 0.0 && x <= 1.0) ++counts[bin_of(x, bins)];
  return counts;
}

double equalised_coordinate(const Equalisation& eq, double x) {
  const int n = static_cast<int>(eq.centres.size());
  x = std::clamp(x, 0.0, 1.0);
  if (x >= eq.edges[n]) return 1.0;
  // First edge strictly above x: x lies in [e(j-1), e(j)).
  const auto it = std::upper_bound(eq.edges.begin(), eq.edges.end(), x);
  const int j = static_cast<int>(it - eq.edges.begin());
  const double lo = eq.edges[j - 1], hi = eq.edges[j];
  const double t = hi > lo ? (x - lo) / (hi - lo) : 1.0;
  return (j - 1 + t) / n;
}

}  // namespace eyehand::learner
