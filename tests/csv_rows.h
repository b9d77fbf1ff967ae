// A CSV file the project wrote, as rows of column -> field: tests compare what a command
// wrote (index.csv, metrics tables) by column name. Our fields carry no quotes or commas;
// a row with fewer fields than the header leaves the missing columns out.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace eyehand::testing {

using CsvRow = std::map<std::string, std::string>;

inline std::vector<CsvRow> read_csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    CsvRow row;
    std::stringstream ls(line);
    std::string f;
    for (std::size_t i = 0; i < header.size() && std::getline(ls, f, ','); ++i) row[header[i]] = f;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace eyehand::testing
