// Same scene, same seed -> bit-identical images, within a process and across processes.
#include "tests/sim/render/determinism_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace eyehand::render {
namespace {

std::string run_helper() {
  const std::string command = std::string("'") + RENDER_HASH_EXE + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "popen failed";
  std::string out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get()) != nullptr) out += buf.data();
  return out;
}

TEST(Determinism, SameSceneTwiceInOneProcessIsBitIdentical) {
  const std::string first = testing::determinism_hashes();
  const std::string second = testing::determinism_hashes();
  EXPECT_EQ(first, second);
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 2);
}

TEST(Determinism, SameSceneInTwoProcessesIsBitIdentical) {
  const std::string here = testing::determinism_hashes();
  const std::string child_a = run_helper();
  const std::string child_b = run_helper();
  EXPECT_EQ(child_a, child_b);
  EXPECT_EQ(child_a, here);
}

}  // namespace
}  // namespace eyehand::render
