// Data sets and completion manifests that parse but are not what they claim: a pointing
// samples.csv cut at a row boundary, a completion manifest with mistyped fields or a
// path outside its folder.
#include "tools/protocols/completion.h"
#include "tools/protocols/pointing_data.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace eyehand::protocols {
namespace {

std::string pointing_csv(int rows, int test_every) {
  const auto& columns = pointing_csv_columns();
  std::string csv;
  for (std::size_t c = 0; c < columns.size(); ++c) csv += (c ? "," : "") + columns[c].first;
  csv += "\n";
  for (int n = 0; n < rows; ++n) {
    csv += std::to_string(n) + "," + (n % test_every == 0 ? "1" : "0");
    for (std::size_t c = 2; c < columns.size(); ++c) csv += ",0.5";
    csv += "\n";
  }
  return csv;
}

std::string pointing_manifest(int samples, int test) {
  nlohmann::ordered_json m;
  m["samples"] = samples;
  m["train_samples"] = samples - test;
  m["test_samples"] = test;
  m["complete"] = true;
  return m.dump();
}

std::string error_of_parse(const std::string& manifest, const std::string& csv) {
  try {
    parse_pointing_data(manifest, csv, "manifest.json", "samples.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(BadDataSets, APointingSetCutToTwentyOfSixtyRowsIsRefused) {
  EXPECT_EQ(error_of_parse(pointing_manifest(60, 20), pointing_csv(60, 3)), "");
  const std::string cut = error_of_parse(pointing_manifest(60, 20), pointing_csv(20, 3));  // was reported on as whole
  EXPECT_EQ(cut, "samples.csv: 20 samples (13 train, 7 test), the manifest says 60 (40 train, 20 test): the file was cut "
                 "or mixed with another");
  EXPECT_EQ(error_of_parse(pointing_manifest(20, 7), pointing_csv(20, 3)), "") << "a short set its manifest states";
  const std::string mistyped = error_of_parse(R"({"complete": true, "samples": "60"})", pointing_csv(20, 3));
  EXPECT_EQ(mistyped, "manifest.json: samples is missing or not a count");
  EXPECT_EQ(error_of_parse(R"({"complete": 1})", pointing_csv(1, 1)),
            "manifest.json: the data set is not complete (\"complete\": true missing)");
}

std::string error_of_completion(const std::string& text) {
  try {
    parse_completion_manifest(text, "networks/manifest.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(BadDataSets, ACompletionManifestsMistypedFieldsNameTheFileNotTheJsonLibrary) {
  const auto files = parse_completion_manifest(
      R"({"command": "train", "files": [{"path": "stage1/network_he.ehn", "bytes": 12}], "complete": true})", "m");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].path, "stage1/network_he.ehn");
  EXPECT_EQ(files[0].bytes, 12u);
  for (const std::string bad : {R"({"files": [], "complete": 1})", R"({"files": [3], "complete": true})",
                                R"({"files": [{"path": 3, "bytes": 1}], "complete": true})",
                                R"({"files": [{"path": "a", "bytes": -1}], "complete": true})", "[]", "{"}) {
    const std::string why = error_of_completion(bad);
    EXPECT_EQ(why.rfind("networks/manifest.json: ", 0), 0u) << bad << ": " << why;
    EXPECT_EQ(why.find("json.exception"), std::string::npos) << bad << ": " << why;
  }
  const std::string outside = error_of_completion(R"({"files": [{"path": "../../etc/passwd", "bytes": 1}], "complete": true})");
  EXPECT_NE(outside.find("not a file inside the folder"), std::string::npos) << outside;
}

TEST(BadDataSets, ASamplesCsvThatIsAFifoOrDevZeroIsRefusedByName) {
  eyehand::testing::TempDir tmp("bad_pointing_files");
  std::ofstream(tmp.path() / "manifest.json") << pointing_manifest(1, 1);
  ASSERT_EQ(::mkfifo((tmp.path() / "samples.csv").c_str(), 0600), 0);
  try {
    read_pointing_data(tmp.path());  // used to wait for a writer forever
    FAIL() << "a FIFO was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("samples.csv: is a named pipe (FIFO)"), std::string::npos) << e.what();
  }
  std::filesystem::remove(tmp.path() / "samples.csv");
  std::filesystem::create_symlink("/dev/zero", tmp.path() / "samples.csv");
  try {
    read_pointing_data(tmp.path());  // used to end in bad_alloc
    FAIL() << "/dev/zero was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("samples.csv: is a character device"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eyehand::protocols
