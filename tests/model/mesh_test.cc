#include "model/mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace eyehand::model {
namespace {

const std::string kMeshes = std::string(EYEHAND_TEST_FIXTURES) + "/model/eyehand_test_arm/meshes/";

TEST(Mesh, ObjBoxHasTwelveTrianglesAndItsMaterialColour) {
  const auto mesh = load_mesh(kMeshes + "upper_arm.obj");
  EXPECT_EQ(mesh->indices.size(), 36u);
  ASSERT_EQ(mesh->positions.size(), mesh->normals.size());
  ASSERT_EQ(mesh->positions.size(), mesh->colors.size());
  EXPECT_TRUE(mesh->has_file_colors);
  EXPECT_TRUE(mesh->colors[0].isApprox(Eigen::Vector4f(0.2f, 0.3f, 0.8f, 1.0f)));
  Eigen::Vector3f lo = mesh->positions[0], hi = mesh->positions[0];
  for (const auto& p : mesh->positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3f(0.09f, 0.09f, 0.13f), 1e-4f));
}

TEST(Mesh, StlGetsUnitNormalsAndNoFileColours) {
  const auto mesh = load_mesh(kMeshes + "forearm.stl");
  EXPECT_EQ(mesh->indices.size(), 24u * 3u);
  EXPECT_FALSE(mesh->has_file_colors);
  for (const auto& n : mesh->normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-4f);
}

TEST(Mesh, SamePathIsCachedWithinTheProcess) {
  EXPECT_EQ(load_mesh(kMeshes + "wrist.stl").get(), load_mesh(kMeshes + "wrist.stl").get());
}

TEST(Mesh, MissingAndUnparseableFilesThrowNamingTheFile) {
  EXPECT_THAT([] { load_mesh(kMeshes + "nope.stl"); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("nope.stl: mesh file does not exist")));
  const std::string broken = std::string(EYEHAND_TEST_FIXTURES) + "/model/broken_mesh.dae";
  EXPECT_THAT([&] { load_mesh(broken); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("broken_mesh.dae: cannot parse the mesh")));
}

}  // namespace
}  // namespace eyehand::model
