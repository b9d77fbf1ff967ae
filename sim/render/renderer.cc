#include "sim/render/renderer.h"

#include "model/image_files/image_files.h"
#include "sim/render/egl_context.h"
#include "sim/render/framebuffer.h"
#include "sim/render/gl.h"
#include "sim/render/gpu_mesh.h"
#include "sim/render/scene_geometry.h"
#include "sim/render/sensor_noise.h"
#include "sim/render/shader_program.h"
#include "sim/render/tessellate.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace eyehand::render {
namespace {

struct Marker {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector4d rgba = Eigen::Vector4d::Ones();
  bool emissive = false;
};

// One object's transforms for the current frame, shared by both eyes.
struct ObjectPose {
  Eigen::Matrix4f world_T_model;
  Eigen::Matrix3f normal_matrix;
};

// An image file as a mipmapped OpenGL texture, repeated beyond [0, 1] as mesh tools
// expect. OpenCV's first row is the image's top, OpenGL's texture row 0 is v = 0, the
// bottom: flipped on upload. Throws std::runtime_error naming the file.
GlTexture load_texture(const std::filesystem::path& image) {
  cv::Mat bgr = eyehand::read_image(image, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(image.string() + ": cannot read the texture image");
  cv::flip(bgr, bgr, 0);
  GlTexture texture = make_texture();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(bgr.step[0] / 3));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, bgr.cols, bgr.rows, 0, GL_BGR, GL_UNSIGNED_BYTE, bgr.data);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl(("uploading the texture " + image.string()).c_str());
  return texture;
}

// A sphere holding every vertex a range's triangles use (model frame): the centre of
// their bounding box and the farthest of them from it.
struct BoundingSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

BoundingSphere bound(const CpuMesh& mesh, const MeshRange& range) {
  Eigen::AlignedBox3d box;
  auto vertex = [&](std::uint32_t k) {
    return mesh.positions[range.base_vertex + mesh.indices[range.first_index + k]].cast<double>().eval();
  };
  for (std::uint32_t k = 0; k < range.index_count; ++k) box.extend(vertex(k));
  BoundingSphere b;
  if (box.isEmpty()) return b;
  b.centre = box.center();
  for (std::uint32_t k = 0; k < range.index_count; ++k) b.radius = std::max(b.radius, (vertex(k) - b.centre).norm());
  return b;
}

// Whether a sphere (world frame) can cover a pixel of `region` (image pixels) of this
// view; with a pixel's margin for rounding, so that what is skipped could not have
// changed a pixel there.
bool may_cover(const PinholeCamera& camera, const Eigen::Isometry3d& optical_T_world, const BoundingSphere& s,
               const cv::Rect& region) {
  const auto box = sphere_image_bounds(camera, optical_T_world * s.centre, s.radius);
  if (!box) return false;
  return box->max().x() >= region.x - 1.5 && box->min().x() <= region.x + region.width + 0.5 &&
         box->max().y() >= region.y - 1.5 && box->min().y() <= region.y + region.height + 0.5;
}

ObjectPose make_pose(const Eigen::Affine3d& world_T_model) {
  ObjectPose pose;
  pose.world_T_model = world_T_model.matrix().cast<float>();
  pose.normal_matrix = world_T_model.linear().inverse().transpose().cast<float>();
  return pose;
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  int link_count = 0;
  std::shared_ptr<EglContext> context;
  std::optional<ShaderProgram> program, textured_program, ground_program;
  std::vector<GlTexture> textures;  // DrawItem::texture indexes it
  std::optional<GpuMesh> mesh;
  std::vector<DrawItem> items;
  MeshRange ground_range, unit_sphere_range;
  std::map<std::string, Marker> markers;
  // One target per image size in use (a viewer alternates eye and overview sizes).
  std::map<std::pair<int, int>, Framebuffer> framebuffers;
  Framebuffer* framebuffer = nullptr;
  SensorNoise noise;
  // The next render's noise: the camera's exposure number (set_noise_exposure), counted
  // on by one after every render so that renders nobody numbers each get new noise.
  std::uint64_t noise_exposure = 0;
  std::uint32_t noise_camera = 0;
  cv::Mat rgba;        // read-back scratch
  cv::Mat background;  // background_image()'s
  std::vector<ObjectPose> item_poses;
  std::vector<BoundingSphere> item_bounds;        // model frame, per item
  std::vector<BoundingSphere> item_world_bounds;  // this frame's, per item
  int objects_drawn = 0;                          // by the last render, over its eyes
  std::vector<std::pair<float, std::size_t>> draw_order;

  Impl(const model::RobotModel& model, const RenderOptions& opts)
      : options(opts), link_count(static_cast<int>(model.links.size())),
        noise(opts.noise_stddev, opts.noise_seed) {
    options.validate();
    context = EglContext::shared(options.device);
    context->make_current();
    program.emplace(ShaderKind::kObjects);
    ground_program.emplace(ShaderKind::kGround);
    GpuMeshBuilder builder;
    std::vector<std::filesystem::path> images;
    items = build_scene_geometry(model, builder, images);
    if (!images.empty()) textured_program.emplace(ShaderKind::kTexturedObjects);
    for (const auto& image : images) textures.push_back(load_texture(image));
    ground_range = builder.add(tessellate_plane(options.ground_half_extent_m));
    CpuMesh sphere = tessellate_sphere(1.0);
    sphere.set_color(Eigen::Vector4d::Ones());
    unit_sphere_range = builder.add(sphere);
    for (const DrawItem& item : items) item_bounds.push_back(bound(builder.combined(), item.range));
    mesh.emplace(builder);
    self_test();
  }

  ~Impl() {
    // GL objects are deleted by their handles; their context must be current. A program
    // still in use would only be flagged for deletion and outlive the renderer.
    context->make_current();
    glUseProgram(0);
    framebuffers.clear();
    mesh.reset();
    textures.clear();
    program.reset();
    textured_program.reset();
    ground_program.reset();
    // The shared context stays alive for the next renderer, which may be on another thread.
    context->release();
  }

  // A pipeline that silently draws nothing must not pass for a dark scene: clear a
  // small target to a known colour and read it back once.
  void self_test() {
    Framebuffer fb(4, 4, 0);
    fb.bind_for_drawing();
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    cv::Mat px;
    fb.read_rgba(0, 0, 4, 4, px);
    const cv::Vec4b p = px.at<cv::Vec4b>(2, 2);
    if (std::abs(p[0] - 51) > 1 || std::abs(p[1] - 102) > 1 || std::abs(p[2] - 153) > 1) {
      throw std::runtime_error("OpenGL (" + context->gl_renderer() +
                               ") read back a wrong colour from a cleared framebuffer");
    }
  }

  void check_inputs(const PinholeCamera& camera, const std::vector<Eigen::Isometry3d>& links) const {
    camera.validate();
    if (static_cast<int>(links.size()) != link_count) {
      throw std::invalid_argument("world_T_links has " + std::to_string(links.size()) +
                                  " poses; the model has " + std::to_string(link_count) + " links");
    }
  }

  // Binds a width x height target and clears it, or only `clear_only` (framebuffer
  // pixels; what a region-of-interest render draws and reads).
  void prepare_target(int width, int height, const std::vector<cv::Rect>& clear_only = {}) {
    context->make_current();
    auto found = framebuffers.find({width, height});
    if (found == framebuffers.end()) {
      if (framebuffers.size() >= 4) framebuffers.clear();  // bounded: sizes rarely change
      found = framebuffers.try_emplace({width, height}, width, height, options.msaa_samples).first;
    }
    framebuffer = &found->second;
    framebuffer->bind_for_drawing();
    objects_drawn = 0;
    glClearColor(static_cast<float>(options.background_rgb.x()),
                 static_cast<float>(options.background_rgb.y()),
                 static_cast<float>(options.background_rgb.z()), 1.0f);
    glClearDepth(1.0);
    if (clear_only.empty()) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    } else {
      glEnable(GL_SCISSOR_TEST);
      for (const cv::Rect& r : clear_only) {
        if (r.empty()) continue;
        glScissor(r.x, r.y, r.width, r.height);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      }
      glDisable(GL_SCISSOR_TEST);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    // gl_projection mirrors the image vertically, so outward faces wind clockwise.
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    const Eigen::Vector3f to_light = -options.light_direction.normalized().cast<float>();
    ground_program->use();
    const float ground_light = static_cast<float>(options.ambient) +
                               static_cast<float>(options.diffuse) * std::max(to_light.z(), 0.0f);
    ground_program->set_ground(options.ground_rgb_a.cast<float>(), options.ground_rgb_b.cast<float>(),
                               static_cast<float>(options.ground_tile_m), ground_light);
    for (auto* p : {&program, &textured_program}) {
      if (!*p) continue;
      (*p)->use();
      (*p)->set_light(to_light, static_cast<float>(options.ambient), static_cast<float>(options.diffuse),
                      static_cast<float>(options.specular));
    }
    mesh->bind();
  }

  void compute_item_poses(const std::vector<Eigen::Isometry3d>& links) {
    item_poses.resize(items.size());
    item_world_bounds.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const DrawItem& item = items[i];
      Eigen::Affine3d t = Eigen::Affine3d(links[item.link] * item.link_T_geometry);
      t.scale(item.scale);
      item_poses[i] = make_pose(t);
      item_world_bounds[i] = {t * item_bounds[i].centre, item_bounds[i].radius * item.scale.cwiseAbs().maxCoeff()};
    }
  }

  // One eye at x0 in the target. Only objects that can cover a pixel of `region` (image
  // pixels: the whole image, or the eye's region of interest) are drawn: the others
  // could not change a pixel that is kept, and on llvmpipe each draw costs the calling
  // thread its vertex work whether or not a pixel survives the scissor.
  void draw_view(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical, int x0,
                 const cv::Rect& region) {
    glViewport(x0, 0, camera.width, camera.height);
    const Eigen::Isometry3d optical_T_world = world_T_optical.inverse();
    const Eigen::Matrix4f view_proj =
        (gl_projection(camera) * optical_T_world.matrix()).cast<float>();
    const Eigen::Vector3f eye = world_T_optical.translation().cast<float>();
    if (textured_program) {
      textured_program->use();
      textured_program->set_view(view_proj, eye);
      glActiveTexture(GL_TEXTURE0);
    }
    program->use();
    program->set_view(view_proj, eye);
    const ShaderProgram* in_use = &*program;
    const Eigen::Vector4f white(1, 1, 1, 1);
    bool culling = false;
    auto set_culling = [&culling](bool on) {
      if (on == culling) return;
      culling = on;
      if (on) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    };
    glDisable(GL_CULL_FACE);
    // Near objects first, so that the depth test rejects what they hide before shading.
    draw_order.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      draw_order[i] = {(item_poses[i].world_T_model.block<3, 1>(0, 3) - eye).squaredNorm(), i};
    }
    std::sort(draw_order.begin(), draw_order.end());
    for (const auto& [distance_sq, i] : draw_order) {
      if (!may_cover(camera, optical_T_world, item_world_bounds[i], region)) continue;
      ++objects_drawn;
      set_culling(items[i].closed);
      const ShaderProgram* wanted = items[i].texture >= 0 ? &*textured_program : &*program;
      if (wanted != in_use) {
        in_use = wanted;
        in_use->use();
      }
      if (items[i].texture >= 0) glBindTexture(GL_TEXTURE_2D, textures[items[i].texture].get());
      in_use->set_object(item_poses[i].world_T_model, item_poses[i].normal_matrix, white, items[i].mode);
      GpuMesh::draw(items[i].range);
    }
    if (in_use != &*program) program->use();
    set_culling(true);
    for (const auto& [name, m] : markers) {
      if (!may_cover(camera, optical_T_world, {m.position, m.radius}, region)) continue;
      ++objects_drawn;
      Eigen::Affine3d t = Eigen::Translation3d(m.position) * Eigen::Scaling(m.radius);
      const ObjectPose pose = make_pose(t);
      program->set_object(pose.world_T_model, pose.normal_matrix, m.rgba.cast<float>(),
                          m.emissive ? ShadeMode::kEmissive : ShadeMode::kLit);
      GpuMesh::draw(unit_sphere_range);
    }
    if (options.ground) {
      // Last: most of it is hidden behind the rig and is rejected by the depth test.
      set_culling(false);
      ground_program->use();
      ground_program->set_view(view_proj, eye);
      const ObjectPose pose =
          make_pose(Eigen::Affine3d(Eigen::Translation3d(0, 0, options.ground_height_m)));
      ground_program->set_object(pose.world_T_model, pose.normal_matrix, white, ShadeMode::kLit);
      GpuMesh::draw(ground_range);
    }
  }

  // A new width x height BGR image of the clear colour, as the framebuffer holds it:
  // copied from one kept per size (filling a 3-channel image with a colour is several
  // times slower than copying one).
  cv::Mat background_image(int width, int height) {
    if (background.cols != width || background.rows != height) {
      const auto level = [](double c) { return std::clamp(static_cast<int>(std::lround(c * 255.0)), 0, 255); };
      const Eigen::Vector3d& bg = options.background_rgb;
      background = cv::Mat(height, width, CV_8UC3, cv::Scalar(level(bg.z()), level(bg.y()), level(bg.x())));
    }
    return background.clone();
  }

  // One eye's image from the read-back, with the noise of this exposure's `eye` (0 or 1).
  cv::Mat read_color(int x0, int width, int height, std::uint32_t eye) {
    cv::Mat bgr;
    cv::cvtColor(rgba(cv::Rect(x0, 0, width, height)), bgr, cv::COLOR_RGBA2BGR);
    noise.apply(bgr, noise_exposure, noise_stream(eye));
    return bgr;
  }

  std::uint32_t noise_stream(std::uint32_t eye) const { return 2 * noise_camera + eye; }
  void end_exposure() { ++noise_exposure; }
};

Renderer::Renderer(const model::RobotModel& model, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}

Renderer::~Renderer() = default;

cv::Mat Renderer::render_color(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical,
                               const std::vector<Eigen::Isometry3d>& world_T_links) {
  Impl& s = *impl_;
  s.check_inputs(camera, world_T_links);
  s.prepare_target(camera.width, camera.height);
  s.compute_item_poses(world_T_links);
  s.draw_view(camera, world_T_optical, 0, cv::Rect(0, 0, camera.width, camera.height));
  s.framebuffer->read_rgba(0, 0, camera.width, camera.height, s.rgba);
  cv::Mat bgr = s.read_color(0, camera.width, camera.height, 0);
  s.end_exposure();
  return bgr;
}

cv::Mat Renderer::render_depth(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical,
                               const std::vector<Eigen::Isometry3d>& world_T_links) {
  Impl& s = *impl_;
  s.check_inputs(camera, world_T_links);
  s.prepare_target(camera.width, camera.height);
  s.compute_item_poses(world_T_links);
  s.draw_view(camera, world_T_optical, 0, cv::Rect(0, 0, camera.width, camera.height));
  cv::Mat depth;
  s.framebuffer->read_depth(0, 0, camera.width, camera.height, depth);
  for (int r = 0; r < depth.rows; ++r) {
    float* row = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) {
      row[c] = static_cast<float>(linearize_depth(camera, row[c]));
    }
  }
  return depth;
}

StereoImages Renderer::render_stereo(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_left,
                                     const Eigen::Isometry3d& world_T_right,
                                     const std::vector<Eigen::Isometry3d>& world_T_links) {
  Impl& s = *impl_;
  s.check_inputs(camera, world_T_links);
  // Both eyes side by side in one framebuffer: one clear, one read-back.
  s.prepare_target(2 * camera.width, camera.height);
  s.compute_item_poses(world_T_links);
  const cv::Rect image(0, 0, camera.width, camera.height);
  s.draw_view(camera, world_T_left, 0, image);
  s.draw_view(camera, world_T_right, camera.width, image);
  s.framebuffer->read_rgba(0, 0, 2 * camera.width, camera.height, s.rgba);
  StereoImages out;
  out.left = s.read_color(0, camera.width, camera.height, 0);
  out.right = s.read_color(camera.width, camera.width, camera.height, 1);
  s.end_exposure();
  return out;
}

StereoImages Renderer::render_stereo(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_left,
                                     const Eigen::Isometry3d& world_T_right,
                                     const std::vector<Eigen::Isometry3d>& world_T_links, const StereoRegions& regions) {
  Impl& s = *impl_;
  s.check_inputs(camera, world_T_links);
  const cv::Rect image(0, 0, camera.width, camera.height);
  const cv::Rect left = regions.left.empty() ? image : regions.left & image;
  const cv::Rect right = regions.right.empty() ? image : regions.right & image;
  // The framebuffer's row 0 is the image's top row (gl_projection mirrors v), so a region
  // is a scissor box at its own coordinates, shifted by the eye's place in the target.
  s.prepare_target(2 * camera.width, camera.height, {left, right + cv::Point(camera.width, 0)});
  s.compute_item_poses(world_T_links);
  // Both eyes are drawn before either is read: a read-back waits for the rasterizer.
  const std::tuple<cv::Rect, const Eigen::Isometry3d*, int> eyes[2] = {{left, &world_T_left, 0},
                                                                       {right, &world_T_right, camera.width}};
  for (const auto& [region, pose, x0] : eyes) {
    if (region.empty()) continue;  // outside the image: nothing to draw
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0 + region.x, region.y, region.width, region.height);
    s.draw_view(camera, *pose, x0, region);
    glDisable(GL_SCISSOR_TEST);
  }
  StereoImages out;
  for (const auto& [eye, bgr] : {std::pair{0, &out.left}, std::pair{1, &out.right}}) {
    const auto& [region, pose, x0] = eyes[eye];
    *bgr = s.background_image(camera.width, camera.height);
    if (!region.empty()) {
      s.framebuffer->read_rgba(x0 + region.x, region.y, region.width, region.height, s.rgba);
      cv::Mat inside = (*bgr)(region);
      cv::cvtColor(s.rgba, inside, cv::COLOR_RGBA2BGR);
      // The whole image's noise at these pixels, drawn for these pixels only.
      s.noise.apply(inside, s.noise_exposure, s.noise_stream(eye), region.tl());
    }
  }
  s.end_exposure();
  return out;
}

void Renderer::set_noise_exposure(std::uint64_t exposure, std::uint32_t camera) {
  impl_->noise_exposure = exposure;
  impl_->noise_camera = camera;
}

void Renderer::set_marker(const std::string& name, const Eigen::Vector3d& position_world,
                          double radius_m, const Eigen::Vector4d& rgba, bool emissive) {
  if (!(radius_m > 0 && std::isfinite(radius_m))) {
    throw std::invalid_argument("marker '" + name + "': radius_m = " + std::to_string(radius_m) +
                                " must be positive");
  }
  if (!position_world.allFinite()) {
    throw std::invalid_argument("marker '" + name + "': position_world must be finite");
  }
  if (!((rgba.array() >= 0).all() && (rgba.array() <= 1).all())) {
    throw std::invalid_argument("marker '" + name + "': rgba channels must be in [0, 1]");
  }
  impl_->markers[name] = Marker{position_world, radius_m, rgba, emissive};
}

void Renderer::remove_marker(const std::string& name) { impl_->markers.erase(name); }

const RenderOptions& Renderer::options() const { return impl_->options; }
const EglContext& Renderer::context() const { return *impl_->context; }
int Renderer::link_count() const { return impl_->link_count; }

int Renderer::max_target_side() const {
  impl_->context->make_current();
  GLint renderbuffer = 0, texture = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  return std::min({renderbuffer, texture, viewport[0], viewport[1]});
}
int Renderer::objects_drawn() const { return impl_->objects_drawn; }

}  // namespace eyehand::render
