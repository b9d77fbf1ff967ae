#include "sim/render/shader_program.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace eyehand::render {
namespace {

// Lighting is evaluated per vertex (Gouraud) and the two kinds of surface have their own
// programs with as few interpolated values as possible: on llvmpipe the per-fragment
// work dominates the frame time, and per-pixel Blinn-Phong cost about three times as
// much as this for no visible gain on the rig's finely tessellated meshes.
// Vertex attributes: 0 position (model frame, m), 1 normal, 2 colour (RGBA8 normalised).
// The textured variant is the same source compiled with TEXTURED defined.
constexpr const char* kObjectVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform vec4 u_tint;
uniform int u_mode;
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
out vec3 v_color;
#ifdef TEXTURED
layout(location = 3) in vec2 a_uv;
out vec2 v_uv;
#endif
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  gl_Position = u_view_proj * world;
#ifdef TEXTURED
  v_uv = a_uv;
#endif
  vec3 base = a_color.rgb * u_tint.rgb;
  if (u_mode == 1) {  // emissive: the colour itself, unlit
    v_color = base;
    return;
  }
  vec3 view = normalize(u_eye - world.xyz);
  vec3 n = normalize(u_normal_matrix * a_normal);
  if (dot(n, view) < 0.0) n = -n;  // two-sided: meshes with inconsistent winding still light
  float lambert = max(dot(n, u_light_dir), 0.0);
  vec3 half_vec = normalize(u_light_dir + view);
  float spec = (lambert > 0.0) ? pow(max(dot(n, half_vec), 0.0), 32.0) : 0.0;
  v_color = min(base * (u_ambient + u_diffuse * lambert) + vec3(u_specular * spec), vec3(1.0));
}
)";

constexpr const char* kObjectFragmentShader = R"(
in vec3 v_color;
out vec4 frag_color;
#ifdef TEXTURED
in vec2 v_uv;
uniform sampler2D u_texture;
void main() { frag_color = vec4(v_color * texture(u_texture, v_uv).rgb, 1.0); }
#else
void main() { frag_color = vec4(v_color, 1.0); }
#endif
)";

constexpr const char* kGroundVertexShader = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform float u_tile;
out vec2 v_cell;  // world x, y in units of two tiles
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  gl_Position = u_view_proj * world;
  v_cell = world.xy * (0.5 / u_tile);
}
)";

constexpr const char* kGroundFragmentShader = R"(
in vec2 v_cell;
uniform vec3 u_ground_a;  // already multiplied by the light factor
uniform vec3 u_ground_b;
out vec4 frag_color;
void main() {
  // Which half of a two-tile period each coordinate is in; tiles alternate where they differ.
  vec2 half_period = step(0.5, fract(v_cell));
  frag_color = vec4(mix(u_ground_a, u_ground_b, abs(half_period.x - half_period.y)), 1.0);
}
)";

// `source` after `preamble` (the version line, defines).
GlShader compile(GLenum type, const char* preamble, const char* source, const char* label) {
  GlShader shader(glCreateShader(type));
  const GLuint id = shader.get();
  const char* parts[] = {preamble, source};
  glShaderSource(id, 2, parts, nullptr);
  glCompileShader(id);
  GLint ok = GL_FALSE;
  glGetShaderiv(id, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    glGetShaderInfoLog(id, sizeof log - 1, nullptr, log);
    throw std::runtime_error(std::string(label) + " shader failed to compile: " + log);
  }
  return shader;
}

}  // namespace

void check_gl(const char* what) {
  const GLenum err = glGetError();
  if (err == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", err);
  throw std::runtime_error(std::string("OpenGL error ") + code + " in " + what);
}

ShaderProgram::ShaderProgram(ShaderKind kind) : program_(glCreateProgram()) {
  const bool ground = kind == ShaderKind::kGround;
  const char* preamble = kind == ShaderKind::kTexturedObjects ? "#version 330 core\n#define TEXTURED\n"
                                                                : "#version 330 core\n";
  const GlShader vs = compile(GL_VERTEX_SHADER, preamble, ground ? kGroundVertexShader : kObjectVertexShader,
                              ground ? "ground vertex" : "object vertex");
  const GlShader fs = compile(GL_FRAGMENT_SHADER, preamble, ground ? kGroundFragmentShader : kObjectFragmentShader,
                              ground ? "ground fragment" : "object fragment");
  const GLuint id = program_.get();
  glAttachShader(id, vs.get());
  glAttachShader(id, fs.get());
  glLinkProgram(id);
  GLint ok = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    glGetProgramInfoLog(id, sizeof log - 1, nullptr, log);
    throw std::runtime_error(std::string("shader program failed to link: ") + log);
  }
  glDetachShader(id, vs.get());
  glDetachShader(id, fs.get());
  auto loc = [id](const char* name) { return glGetUniformLocation(id, name); };
  u_view_proj_ = loc("u_view_proj");
  u_eye_ = loc("u_eye");
  u_model_ = loc("u_model");
  u_normal_ = loc("u_normal_matrix");
  u_tint_ = loc("u_tint");
  u_mode_ = loc("u_mode");
  u_light_dir_ = loc("u_light_dir");
  u_ambient_ = loc("u_ambient");
  u_diffuse_ = loc("u_diffuse");
  u_specular_ = loc("u_specular");
  u_ground_a_ = loc("u_ground_a");
  u_ground_b_ = loc("u_ground_b");
  u_tile_ = loc("u_tile");  // -1 where a program lacks a uniform: ignored by glUniform*
  const GLint u_texture = loc("u_texture");
  if (u_texture >= 0) {
    glUseProgram(id);
    glUniform1i(u_texture, 0);  // texture unit 0
    glUseProgram(0);
  }
  check_gl("shader program setup");
}

void ShaderProgram::set_view(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) const {
  glUniformMatrix4fv(u_view_proj_, 1, GL_FALSE, view_proj.data());  // Eigen is column-major
  glUniform3fv(u_eye_, 1, eye.data());
}

void ShaderProgram::set_light(const Eigen::Vector3f& to_light, float ambient, float diffuse,
                              float specular) const {
  glUniform3fv(u_light_dir_, 1, to_light.data());
  glUniform1f(u_ambient_, ambient);
  glUniform1f(u_diffuse_, diffuse);
  glUniform1f(u_specular_, specular);
}

void ShaderProgram::set_ground(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tile,
                               float light_factor) const {
  const Eigen::Vector3f lit_a = (a * light_factor).cwiseMin(1.0f);
  const Eigen::Vector3f lit_b = (b * light_factor).cwiseMin(1.0f);
  glUniform3fv(u_ground_a_, 1, lit_a.data());
  glUniform3fv(u_ground_b_, 1, lit_b.data());
  glUniform1f(u_tile_, tile);
}

void ShaderProgram::set_object(const Eigen::Matrix4f& model, const Eigen::Matrix3f& normal_matrix,
                               const Eigen::Vector4f& tint, ShadeMode mode) const {
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, model.data());
  glUniformMatrix3fv(u_normal_, 1, GL_FALSE, normal_matrix.data());
  glUniform4fv(u_tint_, 1, tint.data());
  glUniform1i(u_mode_, static_cast<int>(mode));
}

}  // namespace eyehand::render
