// libFuzzer target: a pointing data set's manifest and samples.csv
// (tools/protocols/pointing_table.h, parse_pointing_table), what `eyehand pointing
// reproduce --data` reads.
//
// Input: the manifest, a line "~~~~", then the CSV.
//
// Contract checked: every failure is a std::runtime_error whose message starts with one of
// the two labels; a table that parses has exactly the manifest's samples, of which its
// test_samples have the test flag 1, every row pointing_csv_columns() long, indices 0, 1, 2,
// ... in order, every value finite except the true ball's (NaN for a presented ball). A
// crash, a sanitizer report or another exception is a finding.
#include "tools/protocols/pointing_table.h"
#include "tests/fuzz/finding.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

using eyehand::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find("\n~~~~\n");
  const std::string manifest(input.substr(0, cut));
  const std::string csv(cut == std::string_view::npos ? std::string_view() : input.substr(cut + 6));
  try {
    const auto table = eyehand::protocols::parse_pointing_table(manifest, csv, "manifest.json", "samples.csv");
    const auto m = nlohmann::json::parse(manifest);
    if (table.rows.size() != m["samples"].get<std::size_t>()) finding("a table of another count than the manifest's");
    std::size_t test = 0;
    for (std::size_t n = 0; n < table.rows.size(); ++n) {
      const auto& r = table.rows[n];
      if (r.size() != eyehand::protocols::pointing_csv_columns().size()) finding("a row of another length");
      if (r[0] != static_cast<double>(n)) finding("rows out of order");
      test += r[1] == 1;
      for (std::size_t c = 0; c < r.size(); ++c) {
        if (!std::isfinite(r[c]) && !(c >= 6 && c <= 8 && std::isnan(r[c]))) finding("a value that is not finite");
      }
    }
    if (test != m["test_samples"].get<std::size_t>()) finding("test rows other than the manifest's");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("manifest.json", 0) != 0 && what.rfind("samples.csv", 0) != 0)
      finding("error message does not start with a file:", what);
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}
