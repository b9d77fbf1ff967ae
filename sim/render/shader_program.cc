#include "sim/render/shader_program.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace eyehand::render {
namespace {

// Vertex attributes: 0 position (model frame, m), 1 normal, 2 colour (RGBA8 normalised).
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform vec4 u_tint;
out vec3 v_position;
out vec3 v_normal;
out vec4 v_color;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_position = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color * u_tint;
  gl_Position = u_view_proj * world;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;
uniform int u_mode;
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform vec3 u_ground_a;
uniform vec3 u_ground_b;
uniform float u_tile;
out vec4 frag_color;
void main() {
  if (u_mode == 1) {  // emissive: the colour itself, unlit
    frag_color = vec4(v_color.rgb, 1.0);
    return;
  }
  vec3 base = v_color.rgb;
  if (u_mode == 2) {  // ground: checker tiles in world x, y
    vec2 cell = floor(v_position.xy / u_tile);
    base = (mod(cell.x + cell.y, 2.0) < 0.5) ? u_ground_a : u_ground_b;
  }
  vec3 view = normalize(u_eye - v_position);
  vec3 n = normalize(v_normal);
  if (dot(n, view) < 0.0) n = -n;  // two-sided: meshes with inconsistent winding still light
  float lambert = max(dot(n, u_light_dir), 0.0);
  vec3 half_vec = normalize(u_light_dir + view);
  float spec = (lambert > 0.0) ? pow(max(dot(n, half_vec), 0.0), 32.0) : 0.0;
  vec3 c = base * (u_ambient + u_diffuse * lambert) + vec3(u_specular * spec);
  frag_color = vec4(min(c, vec3(1.0)), 1.0);
}
)";

GlShader compile(GLenum type, const char* source, const char* label) {
  GlShader shader(glCreateShader(type));
  const GLuint id = shader.get();
  glShaderSource(id, 1, &source, nullptr);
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

ShaderProgram::ShaderProgram() : program_(glCreateProgram()) {
  const GlShader vs = compile(GL_VERTEX_SHADER, kVertexShader, "vertex");
  const GlShader fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, "fragment");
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
  u_tile_ = loc("u_tile");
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

void ShaderProgram::set_ground(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tile) const {
  glUniform3fv(u_ground_a_, 1, a.data());
  glUniform3fv(u_ground_b_, 1, b.data());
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
