// libFuzzer target: the saved-network loader (learner/hebbian_io.h) on arbitrary bytes.
//
// Contract checked: parse_hebbian either returns a usable network or throws std::runtime_error
// whose message starts with the source name; a loaded network predicts and trains without
// crashing (recall may throw the documented std::runtime_error on activities that sum to zero,
// predict std::invalid_argument on an input its scaler maps out of the finite range). Anything
// else - a crash, an AddressSanitizer or UndefinedBehaviorSanitizer report, another exception,
// a hang - is a finding.
#include "learner/hebbian_io.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

using eyehand::fuzz::finding;

using eyehand::learner::HebbianNetwork;

constexpr const char* kSource = "fuzz-input.ehb";
constexpr std::string_view kTrailerPrefix = "\nchecksum fnv1a64 ";
constexpr std::size_t kTrailerSize = 18 + 16 + 1;

// Recall and one training step on a network that loaded: must not crash.
void exercise(HebbianNetwork net) {
  const Eigen::VectorXd sensory = net.shape().sensory_scaler.in_min();
  const Eigen::VectorXd motor = net.shape().motor_scaler.in_max();
  try {
    (void)net.predict(sensory);
    net.train_step(sensory, motor);
    (void)net.predict(sensory);
  } catch (const std::runtime_error&) {    // documented: no motor activity to read out
  } catch (const std::invalid_argument&) {  // documented: a value the scalers map to non-finite
  }
}

void parse(std::string_view bytes) {
  try {
    exercise(eyehand::learner::parse_hebbian(bytes, kSource));
  } catch (const std::runtime_error& e) {
    if (std::string_view(e.what()).substr(0, std::string_view(kSource).size() + 2) != std::string(kSource) + ": ")
      finding("error message does not start with the source name", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception", e.what());
  }
}

// The bytes before the trailer (or all of them) with a correct checksum trailer appended: almost
// every mutation breaks the checksum, and this lets the fuzzer reach the checks behind it.
std::string with_valid_checksum(std::string_view bytes) {
  std::string body(bytes);
  if (body.size() >= kTrailerSize && std::string_view(body).substr(body.size() - kTrailerSize, 18) == kTrailerPrefix)
    body.resize(body.size() - kTrailerSize);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(eyehand::learner::fnv1a64(body.data(), body.size())));
  return body + std::string(kTrailerPrefix) + hex + "\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  parse(bytes);
  parse(with_valid_checksum(bytes));
  return 0;
}
