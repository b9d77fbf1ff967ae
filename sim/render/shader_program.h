// The renderer's shader programs. Objects: Lambert + Blinn-Phong from one directional
// light plus ambient, evaluated per vertex, or their unlit colour when emissive.
// Textured objects: the same, multiplied by an image sampled per pixel (texture unit 0).
// Ground: a checker of two colours in world x, y, lit by the same light (constant over
// a plane, so it is a uniform).
#pragma once

#include "sim/render/gl_handle.h"

#include <Eigen/Core>

namespace eyehand::render {

enum class ShadeMode : int { kLit = 0, kEmissive = 1 };

enum class ShaderKind { kObjects, kTexturedObjects, kGround };

class ShaderProgram {
 public:
  // Compiles and links; throws std::runtime_error with the GLSL log on failure.
  // Requires a current OpenGL 3.3 core context.
  explicit ShaderProgram(ShaderKind kind);

  void use() const { glUseProgram(program_.get()); }
  // The setters act on this program, which must be in use.
  void set_view(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye_world) const;
  void set_light(const Eigen::Vector3f& to_light_world, float ambient, float diffuse,
                 float specular) const;
  void set_ground(const Eigen::Vector3f& color_a, const Eigen::Vector3f& color_b, float tile_m,
                  float light_factor) const;
  void set_object(const Eigen::Matrix4f& world_T_model, const Eigen::Matrix3f& normal_matrix,
                  const Eigen::Vector4f& tint, ShadeMode mode) const;

 private:
  GlProgram program_;
  GLint u_view_proj_, u_eye_, u_model_, u_normal_, u_tint_, u_mode_;
  GLint u_light_dir_, u_ambient_, u_diffuse_, u_specular_;
  GLint u_ground_a_, u_ground_b_, u_tile_;
};

}  // namespace eyehand::render
