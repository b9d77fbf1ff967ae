// samples.csv of a pointing data set as a table: its columns, and the checked parse of
// its text against the manifest's counts. Apart from the data set itself
// (pointing_data.h), so that the fuzz target links the parser alone.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace eyehand::protocols {

// The column names of samples.csv, in order, and what each means (for the manifest).
const std::vector<std::pair<std::string, std::string>>& pointing_csv_columns();

struct PointingTable {
  std::vector<std::vector<double>> rows;  // one per sample, pointing_csv_columns() long
  nlohmann::ordered_json collection;      // the manifest's "collection", null when absent
};

// Throws std::runtime_error naming the label (and the line and column for a bad value;
// NaN is allowed only in ball_x..ball_z) when the manifest is not JSON or not complete,
// its samples / train_samples / test_samples are not counts, the CSV's header is not
// pointing_csv_columns(), a row is malformed, out of order (index) or not a 0/1 test flag,
// or the rows are not the manifest's counts (a file cut at a row boundary).
PointingTable parse_pointing_table(const std::string& manifest_text, const std::string& csv_text,
                                   const std::string& manifest_label, const std::string& csv_label);

}  // namespace eyehand::protocols
