// Prints the hashes of the determinism scene; determinism_test.cc runs this program
// twice to compare images drawn in separate processes.
#include "tests/sim/render/determinism_scene.h"

#include <iostream>

int main() {
  try {
    std::cout << eyehand::render::testing::determinism_hashes();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "render_hash: " << e.what() << "\n";
    return 1;
  }
}
