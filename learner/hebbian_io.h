// Saving and loading a trained Hebbian network, and writing the samples it learned from.
//
// File format "eyehand-hebbian v1" (all text lines end in '\n'):
//   line 1:  eyehand-hebbian v1
//   header:  one "key value [value ...]" line per field, doubles printed with 17 significant
//            digits (exact round trip): the HebbianConfig fields by name (neurons_per_dim, sigma,
//            eta, training_weight, sensory_allocation, motor_allocation, seed, epochs,
//            sigma_follows_spacing, readout, local_peak_radius, activity_cutoff), updates,
//            sensory_dims, motor_dims, sensory_centres_<d>, sensory_sigmas_<d>, motor_centres_<d>,
//            motor_sigmas_<d>, sensory_scaler_in_min, sensory_scaler_in_max, sensory_scaler_out
//            (lo hi), the same three for motor_scaler, weights_rows, weights_cols,
//            weights_layout (always "sensory_major_f64le");
//   line:    end_header
//   binary:  rows * cols little-endian IEEE doubles S, sensory-major (S(i, k) at k * rows + i),
//            then rows doubles of per-row scale: W(i, k) = scale(i) * S(i, k), exactly the
//            in-memory state, so a loaded network predicts bit-identically;
//   trailer: "\nchecksum fnv1a64 <16 lowercase hex digits>\n", FNV-1a 64 of every byte before
//            the trailer.
#pragma once

#include "model/core/fnv1a.h"
#include "learner/hebbian_network.h"

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace eyehand::learner {

inline constexpr const char* kHebbianFormat = "eyehand-hebbian v1";

// Writes to `path` + ".tmp" and renames it over `path`, so a failed save never leaves a half
// file under the final name. Throws std::runtime_error naming the file on any I/O failure.
void save_hebbian(const HebbianNetwork& network, const std::string& path);

// Throws std::runtime_error whose message starts with the file name and says what is wrong:
// cannot open, wrong format or version, truncated, checksum mismatch, a missing, repeated,
// unknown or unparsable header field (named), an integer out of its range, sizes that do not
// match the shape, or weights that fail HebbianWeights::from_parts (all zero, a zero weight, a
// row that does not sum to 1, ...).
HebbianNetwork load_hebbian(const std::string& path);

// The same from the file's bytes; `source` (a file name) starts every error message.
HebbianNetwork parse_hebbian(std::string_view bytes, const std::string& source);

// FNV-1a 64-bit hash of bytes (model/core/fnv1a.h): the checksum of the file's trailer.
using eyehand::fnv1a64;

// The samples a network learned from, as CSV with a header row: for each sample (in training
// order) the raw sensory values s<d>_raw, the normalised ones s<d>_norm (through the network's
// sensory scaler), then m<d>_raw and m<d>_norm. Written via a temp file and rename like
// save_hebbian. Throws std::invalid_argument on mismatched sizes, std::runtime_error on I/O.
void write_training_samples_csv(const std::string& path, const NetworkShape& shape,
                                const Eigen::MatrixXd& sensory_raw, const Eigen::MatrixXd& motor_raw);

}  // namespace eyehand::learner
