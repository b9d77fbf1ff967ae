#include "rig/scene_config.h"

#include "model/rpy.h"

#include <cmath>
#include <system_error>

namespace eyehand::rig {

const char* base_mode_name(BaseMode mode) {
  switch (mode) {
    case BaseMode::kFixed: return "fixed";
    case BaseMode::kFree: return "free";
    case BaseMode::kAuto: return "auto";
  }
  return "?";
}

const char* shape_name(SceneObject::Shape shape) {
  switch (shape) {
    case SceneObject::Shape::kBox: return "box";
    case SceneObject::Shape::kSphere: return "sphere";
    case SceneObject::Shape::kCylinder: return "cylinder";
    case SceneObject::Shape::kMesh: return "mesh";
    case SceneObject::Shape::kUrdf: return "urdf";
  }
  return "?";
}

namespace {

double positive(const Params& p, const std::string& key, double v, const std::string& what) {
  if (!(v > 0)) p.fail(key, what + " must be > 0 m, got " + detail::number_text(v));
  return v;
}

SceneObject read_object(const Params& p, const std::string& name) {
  SceneObject o;
  o.name = name;
  o.line = p.line();
  static const char* const kShapes[] = {"box", "sphere", "cylinder", "mesh", "urdf"};
  std::string given;
  for (const char* key : kShapes) {
    if (!p.has(key)) continue;
    if (!given.empty()) p.fail(key, "an object has one shape; this one has " + given + " and " + key);
    given = key;
  }
  if (given.empty()) p.fail("", "object '" + name + "' has no shape: give one of box, sphere, cylinder, mesh, urdf");
  for (const char* key : kShapes) p.accept(key);  // every shape is a key known here
  p.accept("scale");
  if (given == "box") {
    o.shape = SceneObject::Shape::kBox;
    o.box_size = p.require_vector3("box");
    for (int i = 0; i < 3; ++i) positive(p, "box", o.box_size[i], "every edge");
  } else if (given == "sphere") {
    o.shape = SceneObject::Shape::kSphere;
    o.radius = positive(p, "sphere", p.require<double>("sphere"), "the radius");
  } else if (given == "cylinder") {
    o.shape = SceneObject::Shape::kCylinder;
    const auto v = p.require<std::vector<double>>("cylinder");
    if (v.size() != 2) p.fail("cylinder", "expected [radius, length] in m");
    o.radius = positive(p, "cylinder", v[0], "the radius");
    o.length = positive(p, "cylinder", v[1], "the length");
  } else {
    o.shape = given == "mesh" ? SceneObject::Shape::kMesh : SceneObject::Shape::kUrdf;
    o.file = std::filesystem::absolute(p.require_path(given)).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.file, ec)) p.fail(given, "no such file '" + o.file.string() + "'");
  }
  if (p.has("scale")) {
    if (o.shape != SceneObject::Shape::kMesh) p.fail("scale", "only a mesh is scaled");
    o.scale = p.require_vector3("scale");
    for (int i = 0; i < 3; ++i) positive(p, "scale", o.scale[i], "every factor");
  }
  o.world_T_object.translation() = p.get_vector3("xyz", Eigen::Vector3d::Zero());
  o.world_T_object.linear() = model::rpy_rotation(p.get_vector3("rpy", Eigen::Vector3d::Zero()));
  o.mass = p.get<double>("mass", o.mass);
  if (!(o.mass >= 0)) p.fail("mass", "must be >= 0 kg (0: static), got " + detail::number_text(o.mass));
  if (p.has("rgba")) {
    const auto v = p.require<std::vector<double>>("rgba");
    if (v.size() != 4) p.fail("rgba", "expected [r, g, b, a] in [0, 1]");
    for (std::size_t i = 0; i < 4; ++i)
      if (!(v[i] >= 0 && v[i] <= 1)) p.fail("rgba", "item " + std::to_string(i) + " = " + detail::number_text(v[i]) + " must be in [0, 1]");
    o.rgba = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  }
  if (p.has("texture")) {
    if (o.shape != SceneObject::Shape::kBox) p.fail("texture", "only a box takes a texture (a mesh brings its own)");
    o.texture = std::filesystem::absolute(p.require_path("texture")).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.texture, ec)) p.fail("texture", "no such file '" + o.texture.string() + "'");
  }
  p.accept("texture");
  o.friction = p.get_in<double>("friction", o.friction, 0.0, 10.0);
  o.restitution = p.get_in<double>("restitution", o.restitution, 0.0, 1.0);
  o.collide = p.get<bool>("collide", o.collide);
  p.finish();
  return o;
}

}  // namespace

SceneConfig read_scene_config(const Params& scene) {
  SceneConfig cfg;
  const Params floor = scene.section("floor");
  cfg.floor.collide = floor.get<bool>("collide", cfg.floor.collide);
  cfg.floor.friction = floor.get_in<double>("friction", cfg.floor.friction, 0.0, 10.0);
  cfg.floor.restitution = floor.get_in<double>("restitution", cfg.floor.restitution, 0.0, 1.0);
  floor.finish();
  const Params objects = scene.section("objects");
  for (const std::string& name : objects.keys("object")) {
    const Params o = objects.section(name);
    if (!o.node().IsMap()) objects.fail(name, "expected a map with a shape (box, sphere, cylinder, mesh, urdf)");
    cfg.objects.push_back(read_object(o, name));
  }
  objects.finish();
  scene.finish();
  return cfg;
}

}  // namespace eyehand::rig
