// The completion marker of train's and reproduce's folders: written last, listing every
// file with its size, and checked against the folder as it is when a later command reads it.
#include "tools/protocols/completion.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// The message require_complete_folder throws, or "" when it accepts the folder.
std::string refusal(const fs::path& dir) {
  try {
    require_complete_folder(dir);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

class Completion : public ::testing::Test {
 protected:
  void SetUp() override {
    write(dir() / "stage1" / "network_he.ehn", "twelve bytes");
    write(dir() / "stage2" / "train_raw.csv", "a,b\n1,2\n");
    write(dir() / "stage2" / ".network_he.ehn.partial", "half");  // a killed writer's leftover
  }
  fs::path dir() const { return tmp_.path(); }
  testing::TempDir tmp_{"completion"};
};

TEST_F(Completion, AFolderWithoutItsManifestIsRefusedByName) {
  EXPECT_NE(refusal(dir()).find(dir().string() + ": incomplete, no manifest.json"), std::string::npos) << refusal(dir());
}

TEST_F(Completion, TheManifestListsEveryPublishedFileWithItsSizeAndSaysCompleteLast) {
  write_completion_manifest(dir(), "train");
  std::ifstream in(dir() / "manifest.json");
  const auto m = nlohmann::ordered_json::parse(in);
  EXPECT_EQ(m.at("command"), "train");
  const auto expected = nlohmann::ordered_json::parse(
      R"([{"path": "stage1/network_he.ehn", "bytes": 12}, {"path": "stage2/train_raw.csv", "bytes": 8}])");
  EXPECT_EQ(m.at("files"), expected);
  EXPECT_EQ(m.items().begin().key(), "command");
  EXPECT_EQ((--m.end()).key(), "complete");
  EXPECT_EQ(m.at("complete"), true);
  EXPECT_EQ(refusal(dir()), "");
}

TEST_F(Completion, AMissingOrChangedFileIsNamed) {
  write_completion_manifest(dir(), "reproduce");
  write(dir() / "stage2" / "train_raw.csv", "a,b\n1,");  // cut short after the manifest
  EXPECT_NE(refusal(dir()).find("lists 'stage2/train_raw.csv', which is missing or of another size"), std::string::npos)
      << refusal(dir());
  write(dir() / "stage2" / "train_raw.csv", "a,b\n1,2\n");
  EXPECT_EQ(refusal(dir()), "");
  fs::remove(dir() / "stage1" / "network_he.ehn");
  EXPECT_NE(refusal(dir()).find("lists 'stage1/network_he.ehn'"), std::string::npos) << refusal(dir());
}

TEST_F(Completion, AManifestThatDoesNotSayCompleteIsRefused) {
  write(dir() / "manifest.json", R"({"command": "train", "files": [], "complete": false})");
  EXPECT_NE(refusal(dir()).find("does not say \"complete\": true"), std::string::npos) << refusal(dir());
  write(dir() / "manifest.json", R"({"command": "train", "files": [], "comp)");
  EXPECT_NE(refusal(dir()).find("does not say \"complete\": true"), std::string::npos) << refusal(dir());
}

}  // namespace
}  // namespace eyehand::protocols
