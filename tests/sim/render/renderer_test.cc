// Renderer behaviour with hand-built models: plausible images, depth against analytic
// planes, stereo against single renders, inputs rejected with clear messages, noise.
#include "sim/render/renderer.h"

#include "sim/render/egl_context.h"
#include "sim/render/render_info.h"
#include "tests/sim/render/test_scenes.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <tuple>
#include <vector>
#include <string>

namespace eyehand::render {
namespace {

using testing::look_at;

PinholeCamera eye_camera() { return PinholeCamera::from_hfov(640, 480, 50.0 * M_PI / 180.0); }

std::vector<Eigen::Isometry3d> table_links() {
  Eigen::Isometry3d led = Eigen::Isometry3d::Identity();
  led.translation() = Eigen::Vector3d(0.1, 0.0, 0.85);
  return {Eigen::Isometry3d::Identity(), led};
}

TEST(RenderOptions, DefaultsAreValid) { EXPECT_NO_THROW(RenderOptions{}.validate()); }

TEST(RenderOptions, RejectsBadFieldsByName) {
  auto expect_field = [](const RenderOptions& o, const std::string& field) {
    try {
      o.validate();
      FAIL() << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("RenderOptions." + field), std::string::npos) << e.what();
    }
  };
  RenderOptions o;
  o.background_rgb.x() = 1.5;
  expect_field(o, "background_rgb");
  o = {};
  o.light_direction.setZero();
  expect_field(o, "light_direction");
  o = {};
  o.noise_stddev = -1;
  expect_field(o, "noise_stddev");
  o = {};
  o.msaa_samples = 3;
  expect_field(o, "msaa_samples");
  o = {};
  o.ground_tile_m = 0;
  expect_field(o, "ground_tile_m");
}

TEST(Renderer, ReportsTheHeadlessContext) {
  const auto info = render_info();
  EXPECT_FALSE(info.at("gl_renderer").get<std::string>().empty());
  EXPECT_FALSE(info.at("gl_version").get<std::string>().empty());
  EXPECT_FALSE(info.at("egl_platform").get<std::string>().empty());
}

// Sky above, checkered ground below: not black, not flat.
TEST(Renderer, EmptySceneIsPlausibleAndNotBlack) {
  Renderer r(testing::model_with_links({model::Link{}}));
  const auto cam = eye_camera();
  const std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity()};
  // Looking at the horizon: half sky, half ground.
  const cv::Mat horizon = r.render_color(cam, look_at({0, 0, 1.4}, {3, 0, 0.9}), links);
  // Looking straight down-ish at the ground only.
  const cv::Mat ground = r.render_color(cam, look_at({0, 0, 1.4}, {0.5, 0.1, 0}), links);
  for (const cv::Mat* img : {&horizon, &ground}) {
    ASSERT_EQ(img->type(), CV_8UC3);
    ASSERT_EQ(img->cols, 640);
    ASSERT_EQ(img->rows, 480);
    cv::Scalar mean, stddev;
    cv::meanStdDev(*img, mean, stddev);
    const double brightness = (mean[0] + mean[1] + mean[2]) / 3.0;
    EXPECT_GT(brightness, 60.0);
    EXPECT_LT(brightness, 240.0);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 15.0);
  }
  // The top of the horizon view is sky: the background colour, which is bluish (B > R).
  const cv::Vec3b sky = horizon.at<cv::Vec3b>(5, 320);
  EXPECT_GT(sky[0], sky[2]);
  // The bottom is ground: greyish, darker than the sky.
  const cv::Vec3b floor = horizon.at<cv::Vec3b>(470, 320);
  EXPECT_LT(floor[0] + floor[1] + floor[2], sky[0] + sky[1] + sky[2]);
}

TEST(Renderer, DepthOfAWallFacingTheCameraIsItsDistance) {
  const double distance = 1.2345;
  model::Link wall;
  // Its front face at x = distance.
  wall.visuals.push_back(testing::box_visual({0.05, 6, 6}, {distance + 0.025, 0, 0}, {0.5, 0.5, 0.5, 1}));
  RenderOptions options;
  options.ground = false;
  Renderer r(testing::model_with_links({wall}), options);
  const auto cam = eye_camera();
  const cv::Mat depth = r.render_depth(cam, look_at({0, 0, 0}, {1, 0, 0}), {Eigen::Isometry3d::Identity()});
  ASSERT_EQ(depth.type(), CV_32FC1);
  double worst = 0;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) worst = std::max(worst, std::abs(depth.at<float>(v, u) - distance));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Renderer, DepthOfTheGroundMatchesRayIntersection) {
  Renderer r(testing::model_with_links({model::Link{}}));
  const auto cam = eye_camera();
  const Eigen::Isometry3d world_T_optical = look_at({0, 0, 1.3}, {1.5, 0.4, 0});
  const cv::Mat depth = r.render_depth(cam, world_T_optical, {Eigen::Isometry3d::Identity()});
  const Eigen::Matrix3d k_inv = cam.intrinsic_matrix().inverse();
  int checked = 0;
  double worst = 0;
  for (int v = 0; v < depth.rows; v += 7) {
    for (int u = 0; u < depth.cols; u += 7) {
      const Eigen::Vector3d ray_opt = k_inv * Eigen::Vector3d(u, v, 1);  // z = 1
      const Eigen::Vector3d ray_world = world_T_optical.linear() * ray_opt;
      if (ray_world.z() > -1e-3) continue;
      const double z_along_axis = -world_T_optical.translation().z() / ray_world.z();
      if (z_along_axis > 4.0) continue;  // stay well inside the ground square
      worst = std::max(worst, std::abs(depth.at<float>(v, u) - z_along_axis));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 1e-3);
}

TEST(Renderer, DepthIsInfiniteWhereNothingIsDrawn) {
  RenderOptions options;
  options.ground = false;
  Renderer r(testing::model_with_links({model::Link{}}), options);
  const cv::Mat depth = r.render_depth(eye_camera(), look_at({0, 0, 1}, {1, 0, 1}), {Eigen::Isometry3d::Identity()});
  EXPECT_TRUE(std::isinf(depth.at<float>(240, 320)));
}

TEST(Renderer, StereoPairEqualsTwoSingleRenders) {
  Renderer r(testing::table_scene());
  const auto cam = eye_camera();
  const Eigen::Isometry3d left = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const Eigen::Isometry3d right = left * Eigen::Translation3d(0.12, 0, 0);
  const auto links = table_links();
  const StereoImages pair = r.render_stereo(cam, left, right, links);
  const cv::Mat l = r.render_color(cam, left, links);
  const cv::Mat rr = r.render_color(cam, right, links);
  // The left eye is drawn exactly as alone. The right eye sits one image width to the
  // right in the shared framebuffer: coverage is the same (integer offset), but shading
  // interpolation may round differently by one level here and there.
  EXPECT_EQ(cv::norm(pair.left, l, cv::NORM_INF), 0.0);
  EXPECT_LE(cv::norm(pair.right, rr, cv::NORM_INF), 2.0);
  cv::Mat differs;
  cv::compare(pair.right, rr, differs, cv::CMP_NE);
  EXPECT_LT(cv::countNonZero(differs.reshape(1)), 0.01 * differs.total() * 3);
  EXPECT_GT(cv::norm(pair.left, pair.right, cv::NORM_L1), 0.0);
}

// A camera's areas of interest: only the regions are drawn, and inside them every pixel
// is the whole image's, in both eyes, noise included; outside them the background.
TEST(Renderer, RegionsOfInterestHoldTheWholeImagesPixels) {
  for (double noise : {0.0, 4.0}) {
    RenderOptions options;
    options.noise_stddev = noise;
    options.noise_seed = 11;
    Renderer whole(testing::table_scene(), options), regions(testing::table_scene(), options);
    const auto cam = eye_camera();
    const Eigen::Isometry3d left = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
    const Eigen::Isometry3d right = left * Eigen::Translation3d(0.12, 0, 0);
    const auto links = table_links();
    const std::vector<StereoRegions> cases = {{cv::Rect(200, 150, 97, 97), cv::Rect(180, 160, 97, 97)},
                                              {cv::Rect(0, 0, 50, 40), cv::Rect(600, 440, 80, 80)},  // clipped
                                              {cv::Rect(300, 200, 1, 1), cv::Rect()},                // empty: all
                                              {cv::Rect(700, 10, 5, 5), cv::Rect(10, 10, 620, 460)}};  // outside
    for (const StereoRegions& r : cases) {
      const StereoImages full = whole.render_stereo(cam, left, right, links);
      const StereoImages part = regions.render_stereo(cam, left, right, links, r);
      for (const auto& [region, f, p] : {std::tuple{r.left, &full.left, &part.left}, std::tuple{r.right, &full.right, &part.right}}) {
        const cv::Rect image(0, 0, cam.width, cam.height);
        const cv::Rect inside = region.empty() ? image : region & image;
        ASSERT_EQ(p->size(), f->size());
        if (!inside.empty()) {
          EXPECT_EQ(cv::norm((*f)(inside), (*p)(inside), cv::NORM_INF), 0.0) << inside << " noise " << noise;
        }
        if (noise == 0 && inside.area() < image.area()) {
          const cv::Point probe = inside.contains({0, 0}) ? cv::Point(639, 479) : cv::Point(0, 0);
          const cv::Vec3b background = p->at<cv::Vec3b>(probe);
          cv::Mat same;
          cv::inRange(*p, cv::Scalar(background[0], background[1], background[2]),
                      cv::Scalar(background[0], background[1], background[2]), same);
          if (!inside.empty()) same(inside).setTo(255);
          EXPECT_EQ(cv::countNonZero(same), same.rows * same.cols) << "outside " << inside << ": the background only";
          EXPECT_GT(cv::norm(*f, *p, cv::NORM_L1), 0.0) << "the table is drawn outside " << inside << " in the whole image";
        }
      }
    }
  }
}

// Objects that cannot cover a kept pixel are not drawn, and that changes no pixel: a
// grid of small boxes (one per part) and a box behind the camera, whole images and
// windows cutting through the boxes, against a renderer whose every view asks for the
// whole image.
TEST(Renderer, ObjectsOutsideTheKeptPixelsAreSkippedWithoutChangingAPixel) {
  model::Link grid;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      grid.visuals.push_back(testing::box_visual({0.05, 0.05, 0.05}, {-0.4 + 0.11 * i, -0.4 + 0.11 * j, 0.8},
                                        {0.1 + 0.1 * i, 0.2, 0.9 - 0.1 * j, 1}));
    }
  }
  grid.visuals.push_back(testing::box_visual({0.3, 0.3, 0.3}, {1.6, -1.6, 1.8}, {1, 0, 0, 1}));  // behind the eyes
  const model::RobotModel scene = testing::model_with_links({grid});
  Renderer whole(scene), regions(scene);
  const auto cam = eye_camera();
  const Eigen::Isometry3d left = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const Eigen::Isometry3d right = left * Eigen::Translation3d(0.12, 0, 0);
  const std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity()};
  const StereoImages full = whole.render_stereo(cam, left, right, links);
  // At least every box whose centre is in view, never the one behind the eyes.
  int centres_in_view = 0;
  for (const auto& eye : {left, right}) {
    for (int k = 0; k + 1 < static_cast<int>(scene.links[0].visuals.size()); ++k) {
      const auto uv = project(cam, eye, scene.links[0].visuals[k].origin.translation());
      if (uv && uv->x() >= 0 && uv->x() < cam.width && uv->y() >= 0 && uv->y() < cam.height) ++centres_in_view;
    }
  }
  EXPECT_GE(whole.objects_drawn(), centres_in_view);
  EXPECT_GT(centres_in_view, 64);
  EXPECT_LE(whole.objects_drawn(), 2 * 64) << "the box behind the eyes is drawn";
  // Windows through the grid, and windows of ground and sky where no box reaches.
  for (const auto& [r, boxes_there] : {std::pair{StereoRegions{cv::Rect(300, 200, 60, 60), cv::Rect(250, 230, 107, 107)}, true},
                                       std::pair{StereoRegions{cv::Rect(101, 77, 33, 21), cv::Rect(0, 0, 640, 1)}, false},
                                       std::pair{StereoRegions{cv::Rect(500, 300, 140, 180), cv::Rect(7, 400, 9, 80)}, true}}) {
    const StereoImages part = regions.render_stereo(cam, left, right, links, r);
    if (boxes_there) {
      EXPECT_GT(regions.objects_drawn(), 0) << r.left << " " << r.right;
    } else {
      EXPECT_EQ(regions.objects_drawn(), 0) << r.left << " " << r.right;
      EXPECT_GT(cv::norm(full.left, part.left, cv::NORM_L1), 0.0) << "the grid is in the whole image, not in " << r.left;
    }
    EXPECT_LT(regions.objects_drawn(), whole.objects_drawn()) << r.left << " " << r.right;
    EXPECT_EQ(cv::norm(full.left(r.left), part.left(r.left), cv::NORM_INF), 0.0) << r.left;
    EXPECT_EQ(cv::norm(full.right(r.right), part.right(r.right), cv::NORM_INF), 0.0) << r.right;
  }
}

TEST(Renderer, RejectsInvalidIntrinsicsWithTheFieldName) {
  Renderer r(testing::table_scene());
  auto cam = eye_camera();
  cam.fx = -600;
  try {
    r.render_color(cam, look_at({1, 1, 1}, {0, 0, 0.8}), table_links());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fx"), std::string::npos) << e.what();
  }
  cam = eye_camera();
  cam.cy = 1000;
  EXPECT_THROW(r.render_stereo(cam, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), table_links()),
               std::invalid_argument);
}

TEST(Renderer, RejectsAWrongNumberOfLinkPoses) {
  Renderer r(testing::table_scene());
  try {
    r.render_color(eye_camera(), Eigen::Isometry3d::Identity(), {Eigen::Isometry3d::Identity()});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 links"), std::string::npos) << e.what();
  }
}

TEST(Renderer, RejectsAMeshVisualThatWasNotLoaded) {
  model::Link link;
  link.name = "elbow";
  model::Visual v;
  v.geometry.kind = model::Geometry::Kind::kMesh;
  v.geometry.mesh_file = "elbow.stl";
  link.visuals.push_back(v);
  try {
    Renderer r(testing::model_with_links({link}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos) << e.what();
  }
}

TEST(Renderer, MarkersAppearAndDisappear) {
  RenderOptions options;
  options.ground = false;
  Renderer r(testing::model_with_links({model::Link{}}), options);
  const auto cam = eye_camera();
  const Eigen::Isometry3d pose = look_at({0, 0, 0}, {1, 0, 0});
  const std::vector<Eigen::Isometry3d> links{Eigen::Isometry3d::Identity()};
  r.set_marker("target", {1.0, 0, 0}, 0.02, {0, 0, 1, 1}, true);
  cv::Mat img = r.render_color(cam, pose, links);
  EXPECT_EQ(img.at<cv::Vec3b>(240, 320), cv::Vec3b(255, 0, 0));  // BGR: pure blue
  r.remove_marker("target");
  img = r.render_color(cam, pose, links);
  EXPECT_NE(img.at<cv::Vec3b>(240, 320), cv::Vec3b(255, 0, 0));
  EXPECT_THROW(r.set_marker("bad", {1, 0, 0}, 0.0, {0, 0, 1, 1}, true), std::invalid_argument);
  EXPECT_THROW(r.set_marker("bad", {1, 0, 0}, 0.01, {0, 0, 2, 1}, true), std::invalid_argument);
}

TEST(Renderer, ColoursComeOutInBgrOrder) {
  RenderOptions options;
  options.ground = false;
  model::Link led;
  led.visuals.push_back(testing::sphere_visual(0.05, {1, 0, 0, 1}, "led_red"));
  Renderer r(testing::model_with_links({led}), options);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(1, 0, 0);
  const cv::Mat img = r.render_color(eye_camera(), look_at({0, 0, 0}, {1, 0, 0}), {at});
  EXPECT_EQ(img.at<cv::Vec3b>(240, 320), cv::Vec3b(0, 0, 255));
}

TEST(Renderer, TwoRenderersInOneProcessDrawTheSame) {
  Renderer a(testing::table_scene());
  Renderer b(testing::table_scene());
  const auto cam = eye_camera();
  const Eigen::Isometry3d pose = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const cv::Mat ia = a.render_color(cam, pose, table_links());
  const cv::Mat ib = b.render_color(cam, pose, table_links());
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0);
}

// Every GL object a renderer creates is its own and goes with it; frames, stereo pairs
// and markers create none that stay (what bench_soak watches over an hour).
TEST(Renderer, GlObjectsStayConstantOverFramesAndGoWithTheRenderer) {
  const GlObjectCounts before = live_gl_objects();
  {
    Renderer r(testing::table_scene());
    const auto cam = eye_camera();
    auto frame = [&](int i) {
      const Eigen::Isometry3d pose = look_at({0.9, -0.9 + 0.01 * i, 1.4}, {0.0, 0.0, 0.8});
      r.set_marker("target", {0.2, 0.0, 0.9}, 0.02, {0, 0, 1, 1}, true);
      r.render_color(cam, pose, table_links());
      r.render_depth(cam, pose, table_links());
      r.render_stereo(cam, pose, look_at({0.9, -0.8, 1.4}, {0.0, 0.0, 0.8}), table_links());
      r.remove_marker("target");
    };
    frame(0);  // the render target is made for the first frame of its size
    const GlObjectCounts built = live_gl_objects();
    EXPECT_GT(built.buffers, before.buffers);
    EXPECT_GT(built.vertex_arrays, before.vertex_arrays);
    EXPECT_GT(built.framebuffers, before.framebuffers);
    EXPECT_GT(built.programs, before.programs);
    for (int i = 1; i < 20; ++i) frame(i);
    const GlObjectCounts after_frames = live_gl_objects();
    EXPECT_EQ(after_frames.total(), built.total());
    EXPECT_EQ(after_frames.buffers, built.buffers);
    EXPECT_EQ(after_frames.framebuffers, built.framebuffers);
    EXPECT_EQ(after_frames.textures, built.textures);
  }
  const GlObjectCounts gone = live_gl_objects();
  EXPECT_EQ(gone.buffers, before.buffers);
  EXPECT_EQ(gone.vertex_arrays, before.vertex_arrays);
  EXPECT_EQ(gone.framebuffers, before.framebuffers);
  EXPECT_EQ(gone.renderbuffers, before.renderbuffers);
  EXPECT_EQ(gone.programs, before.programs) << "a program in use outlived its renderer";
  EXPECT_EQ(gone.shaders, before.shaders);
  EXPECT_EQ(gone.total(), before.total());
}

TEST(Renderer, NoiseIsSeededAndHasTheRequestedSpread) {
  RenderOptions options;
  options.noise_stddev = 4.0;
  options.noise_seed = 42;
  Renderer clean(testing::table_scene());
  Renderer noisy_a(testing::table_scene(), options);
  Renderer noisy_b(testing::table_scene(), options);
  options.noise_seed = 43;
  Renderer noisy_c(testing::table_scene(), options);
  const auto cam = eye_camera();
  const Eigen::Isometry3d pose = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const cv::Mat base = clean.render_color(cam, pose, table_links());
  const cv::Mat a = noisy_a.render_color(cam, pose, table_links());
  const cv::Mat b = noisy_b.render_color(cam, pose, table_links());
  const cv::Mat c = noisy_c.render_color(cam, pose, table_links());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  // Compare on mid-grey pixels only, where clamping at 0/255 does not bias the spread.
  double sum = 0, sum_sq = 0;
  long n = 0;
  for (int v = 0; v < base.rows; ++v) {
    for (int u = 0; u < base.cols; ++u) {
      for (int ch = 0; ch < 3; ++ch) {
        const int x = base.at<cv::Vec3b>(v, u)[ch];
        if (x < 30 || x > 225) continue;
        const double d = a.at<cv::Vec3b>(v, u)[ch] - x;
        sum += d;
        sum_sq += d * d;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 100000);
  const double mean = sum / n;
  // Rounding adds 1/12 to the variance.
  const double stddev = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(stddev, std::sqrt(16.0 + 1.0 / 12.0), 0.1);
  // A second frame from the same renderer has new noise.
  const cv::Mat a2 = noisy_a.render_color(cam, pose, table_links());
  EXPECT_GT(cv::norm(a, a2, cv::NORM_L1), 0.0);
}

// A camera's exposure number keys its noise: drawn again, whole or in regions, the same
// exposure has the same noise at every pixel; another exposure, another camera or the
// other eye has other noise; without numbers every render is a new exposure.
TEST(Renderer, TheSameExposureHasTheSameNoiseWholeOrInRegions) {
  RenderOptions options;
  options.noise_stddev = 4.0;
  options.noise_seed = 5;
  Renderer renderer(testing::table_scene(), options);
  const auto cam = eye_camera();
  const Eigen::Isometry3d left = look_at({0.9, -0.9, 1.4}, {0.0, 0.0, 0.8});
  const Eigen::Isometry3d right = left * Eigen::Translation3d(0.12, 0, 0);
  const auto links = table_links();
  auto stereo = [&](std::uint64_t exposure, std::uint32_t camera) {
    renderer.set_noise_exposure(exposure, camera);
    return renderer.render_stereo(cam, left, right, links);
  };
  const StereoImages a = stereo(7, 0), again = stereo(7, 0), later = stereo(8, 0), other = stereo(7, 1);
  EXPECT_EQ(cv::norm(a.left, again.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.right, again.right, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.left, later.left, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(a.left, other.left, cv::NORM_L1), 0.0);
  // The two eyes' noise differs: their difference is not the noise-free one.
  Renderer clean(testing::table_scene());
  const StereoImages c = clean.render_stereo(cam, left, right, links);
  cv::Mat noise_left, noise_right;
  cv::subtract(a.left, c.left, noise_left, cv::noArray(), CV_16SC3);
  cv::subtract(a.right, c.right, noise_right, cv::noArray(), CV_16SC3);
  EXPECT_GT(cv::norm(noise_left, noise_right, cv::NORM_L1), 0.0);
  const cv::Rect window(300, 200, 64, 48);
  renderer.set_noise_exposure(7, 0);
  const StereoImages part = renderer.render_stereo(cam, left, right, links, {window, window});
  EXPECT_EQ(cv::norm(a.left(window), part.left(window), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.right(window), part.right(window), cv::NORM_INF), 0.0);
  // Unnumbered renders count on from the last number: each is a new exposure.
  renderer.set_noise_exposure(7, 0);
  const cv::Mat first = renderer.render_color(cam, left, links), second = renderer.render_color(cam, left, links);
  EXPECT_GT(cv::norm(first, second, cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace eyehand::render
