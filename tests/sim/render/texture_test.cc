// Textured meshes: a mesh file whose material's diffuse colour is an image is drawn
// with that image, the right way round; a texture that is missing is an error naming
// the mesh and the image.
#include "sim/render/renderer.h"

#include "model/mesh.h"
#include "model/robot_model.h"
#include "tests/assets.h"
#include "tests/sim/render/test_scenes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace eyehand::render {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// A 1 m square in the z = 0 plane, texture coordinates (0, 0) at its (-x, -y) corner
// and (1, 1) at (+x, +y), whose material is `image`.
fs::path write_textured_square(const fs::path& dir, const std::string& image) {
  fs::create_directories(dir);
  std::ofstream(dir / "board.mtl") << "newmtl board\nKd 1 1 1\nmap_Kd " << image << "\n";
  std::ofstream(dir / "board.obj") << "mtllib board.mtl\n"
                                      "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                      "usemtl board\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  return dir / "board.obj";
}

// Quadrants as the image file holds them (row 0 at the top): red top left, green top
// right, blue bottom left, white bottom right.
void write_quadrant_image(const fs::path& file) {
  cv::Mat bgr(64, 64, CV_8UC3);
  bgr(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(0, 0, 255));
  bgr(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));
  bgr(cv::Rect(0, 32, 32, 32)).setTo(cv::Scalar(255, 0, 0));
  bgr(cv::Rect(32, 32, 32, 32)).setTo(cv::Scalar(255, 255, 255));
  ASSERT_TRUE(cv::imwrite(file.string(), bgr));
}

model::RobotModel board_robot(const fs::path& mesh) {
  const std::string xml = "<robot name='board'><link name='board'><visual><geometry><mesh filename='" +
                          mesh.string() + "'/></geometry></visual></link></robot>";
  return model::parse_urdf(xml, mesh.parent_path(), "board.urdf");
}

class TexturedMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("eyehand_texture_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TexturedMesh, TheImageIsDrawnWithItsTopAtTextureCoordinateVEqualsOne) {
  const fs::path mesh = write_textured_square(dir_, "quadrants.png");
  write_quadrant_image(dir_ / "quadrants.png");
  const model::RobotModel robot = board_robot(mesh);
  const auto& loaded = *robot.links[0].visuals[0].geometry.mesh;
  ASSERT_EQ(loaded.textured.size(), 1u);
  EXPECT_EQ(loaded.textured[0].image, (dir_ / "quadrants.png").lexically_normal());

  RenderOptions options;
  options.ground = false;
  options.specular = 0;
  Renderer renderer(robot, options);
  const PinholeCamera camera = PinholeCamera::from_hfov(320, 240, 60.0 * M_PI / 180.0);
  // Above the square, looking straight down, tilted a little so the image is not symmetric.
  const Eigen::Isometry3d eye = testing::look_at({0.1, -0.2, 1.5}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  const cv::Mat image = renderer.render_color(camera, eye, {Eigen::Isometry3d::Identity()});

  // World points at the quadrants' centres, where the camera model puts them, must show
  // the quadrant's colour of the file: (u, v) = (x + 0.5, y + 0.5), v = 1 the image's top.
  struct Expect {
    Eigen::Vector3d world;
    cv::Vec3b bgr_dominant;  // which channels are bright
    const char* name;
  };
  const Expect expects[] = {{{-0.25, 0.25, 0}, {0, 0, 1}, "red (top left)"},
                            {{0.25, 0.25, 0}, {0, 1, 0}, "green (top right)"},
                            {{-0.25, -0.25, 0}, {1, 0, 0}, "blue (bottom left)"},
                            {{0.25, -0.25, 0}, {1, 1, 1}, "white (bottom right)"}};
  for (const Expect& e : expects) {
    const auto px = project(camera, eye, e.world);
    ASSERT_TRUE(px.has_value()) << e.name;
    const cv::Vec3b c = image.at<cv::Vec3b>(static_cast<int>(px->y()), static_cast<int>(px->x()));
    for (int ch = 0; ch < 3; ++ch) {
      if (e.bgr_dominant[ch]) {
        EXPECT_GT(c[ch], 80) << e.name << " at " << px->transpose() << ": " << c;
      } else {
        EXPECT_LT(c[ch], 20) << e.name << " at " << px->transpose() << ": " << c;
      }
    }
  }
}

TEST_F(TexturedMesh, AMissingImageIsAnErrorNamingTheMeshAndTheImage) {
  const fs::path mesh = write_textured_square(dir_, "nowhere.png");
  EXPECT_THAT([&] { board_robot(mesh); },
              ::testing::ThrowsMessage<std::runtime_error>(AllOf(HasSubstr("board.obj"), HasSubstr("nowhere.png"))));
}

TEST_F(TexturedMesh, AnImageThatIsNotAnImageIsAnErrorNamingIt) {
  const fs::path mesh = write_textured_square(dir_, "garbage.png");
  std::ofstream(dir_ / "garbage.png") << "not a PNG";
  const model::RobotModel robot = board_robot(mesh);
  EXPECT_THAT([&] { Renderer r(robot); },
              ::testing::ThrowsMessage<std::runtime_error>(AllOf(HasSubstr("garbage.png"), HasSubstr("texture"))));
}

// A public robot with COLLADA meshes textured by JPEG images beside them (Barrett's WAM
// in dart-doc: one image per link mesh, referred to as ../images/NAME.jpg).
TEST_F(TexturedMesh, TheWamsColladaMeshesCarryTheirImages) {
  fs::create_directories(dir_);
  fs::create_directory_symlink(fs::path(test::kWamUrdf).parent_path(), dir_ / "herb_description");
  model::ModelLoadOptions options;
  options.package_roots = {dir_};
  const model::RobotModel wam = model::load_urdf(test::kWamUrdf, options);
  std::set<std::string> images;
  for (const auto& link : wam.links) {
    for (const auto& visual : link.visuals) {
      if (!visual.geometry.mesh) continue;
      for (const auto& t : visual.geometry.mesh->textured) {
        EXPECT_TRUE(fs::is_regular_file(t.image)) << t.image;
        EXPECT_GT(t.index_count, 0u);
        images.insert(t.image.filename().string());
      }
    }
  }
  for (const char* name : {"shoulder_256x.jpg", "base_gray_128x.jpg", "upperarm_128x.jpg", "forearm_256x.jpg",
                           "wrist_yaw_128x.jpg", "lpu_128x.jpg"}) {
    EXPECT_EQ(images.count(name), 1u) << name;
  }
  EXPECT_NO_THROW(Renderer r(wam));  // every image decodes and uploads
}

}  // namespace
}  // namespace eyehand::render
