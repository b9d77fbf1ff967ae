#include "rig/edit_distance.h"

#include <gtest/gtest.h>

namespace eyehand::rig {
namespace {

// Values worked by hand from the definition (insert, delete, substitute cost 1 each).
TEST(EditDistance, ClassicPairs) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);       // -f, +n
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("train", "train"), 0u);
}

TEST(EditDistance, IsSymmetricAndCountsATransposedPairAsTwo) {
  EXPECT_EQ(edit_distance("reproduce", "reprodcue"), 2u);
  EXPECT_EQ(edit_distance("reprodcue", "reproduce"), 2u);
  EXPECT_EQ(edit_distance("libeyehand_ptu_plugin.so", "libeyehand_ptu_plugin.so.1"), 2u);
}

}  // namespace
}  // namespace eyehand::rig
