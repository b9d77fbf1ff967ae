#include "rig/backends/sim/scene_objects.h"

#include "model/kinematics.h"
#include "model/mesh.h"
#include "rig/params.h"

#include <memory>

namespace eyehand::rig::simb {
namespace {

model::Visual visual_of(const model::Geometry& g, const SceneObject& o) {
  model::Visual v;
  v.geometry = g;
  model::Material m;
  m.name = "scene object";  // never "led...": objects are lit
  if (o.rgba) m.rgba = *o.rgba;
  v.material = m;
  return v;
}

// A box of `size` (m) as a mesh with `image` on every face: four vertices a face, the
// image upright on the four sides (its up along +z) and unturned on top and bottom;
// texture coordinates as OpenGL takes them (v = 0 at the image's bottom row).
std::shared_ptr<const model::TriangleMesh> textured_box(const Eigen::Vector3d& size, const std::filesystem::path& image) {
  auto mesh = std::make_shared<model::TriangleMesh>();
  const Eigen::Vector3f h = (size / 2).cast<float>();
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX(), y = Eigen::Vector3f::UnitY(), z = Eigen::Vector3f::UnitZ();
  // Each face: its outward normal and the directions of the image's u and v, u x v = normal.
  const Eigen::Vector3f faces[6][3] = {{x, y, z}, {-x, -y, z}, {y, -x, z}, {-y, x, z}, {z, x, y}, {-z, -x, y}};
  for (const auto& [n, u, v] : faces) {
    const Eigen::Vector3f centre = n.cwiseProduct(h), du = u.cwiseProduct(h), dv = v.cwiseProduct(h);
    const auto first = static_cast<std::uint32_t>(mesh->positions.size());
    const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& c : corners) {
      mesh->positions.push_back(centre + (2 * c[0] - 1) * du + (2 * c[1] - 1) * dv);
      mesh->normals.push_back(n);
      mesh->colors.push_back(Eigen::Vector4f::Ones());  // the image is the colour
      mesh->uvs.emplace_back(c[0], c[1]);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(first + i);
  }
  mesh->textured.push_back({image, 0, static_cast<std::uint32_t>(mesh->indices.size())});
  mesh->has_file_colors = true;
  return mesh;
}

[[noreturn]] void fail(const SceneObject& o, const std::string& rig_file, const std::string& problem) {
  throw ConfigError(rig_file, o.line, "scene.objects." + o.name + "." + shape_name(o.shape), problem);
}

}  // namespace

ObjectGeometry object_geometry(const SceneObject& o, const std::vector<std::filesystem::path>& package_roots,
                               const std::string& rig_file) {
  ObjectGeometry out;
  model::Geometry g;
  switch (o.shape) {
    case SceneObject::Shape::kBox:
      g.kind = model::Geometry::Kind::kBox;
      g.box_size = o.box_size;
      break;
    case SceneObject::Shape::kSphere:
      g.kind = model::Geometry::Kind::kSphere;
      g.radius = o.radius;
      break;
    case SceneObject::Shape::kCylinder:
      g.kind = model::Geometry::Kind::kCylinder;
      g.radius = o.radius;
      g.length = o.length;
      break;
    case SceneObject::Shape::kMesh:
      g.kind = model::Geometry::Kind::kMesh;
      g.mesh_file = o.file;
      g.mesh_scale = o.scale;
      try {
        g.mesh = model::load_mesh(o.file);
      } catch (const std::exception& e) {
        fail(o, rig_file, e.what());
      }
      break;
    case SceneObject::Shape::kUrdf: {
      std::shared_ptr<const model::RobotModel> urdf;
      try {
        model::ModelLoadOptions options;
        options.package_roots = package_roots;
        urdf = std::make_shared<const model::RobotModel>(model::load_urdf(o.file, options));
      } catch (const std::exception& e) {
        fail(o, rig_file, e.what());
      }
      // Held rigid at its zero posture, clamped into the limits, in its root's frame.
      const std::vector<int> movable = urdf->movable_joints();
      Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<int>(movable.size()));
      for (std::size_t i = 0; i < movable.size(); ++i) {
        const model::Joint& j = urdf->joints[movable[i]];
        q[static_cast<int>(i)] = std::min(std::max(0.0, j.lower), j.upper);
      }
      const std::vector<Eigen::Isometry3d> links = model::Kinematics(urdf).link_poses(q);
      const Eigen::Isometry3d root_inv = urdf->world_T_root.inverse();
      for (std::size_t l = 0; l < urdf->links.size(); ++l) {
        const Eigen::Isometry3d object_T_link = root_inv * links[l];
        for (const model::Collision& c : urdf->links[l].collisions) {
          model::Collision placed = c;
          placed.origin = object_T_link * c.origin;
          out.collisions.push_back(placed);
        }
        if (urdf->links[l].visuals.empty()) continue;
        ObjectPart part;
        part.object_T_part = object_T_link;
        part.visuals = urdf->links[l].visuals;
        if (o.rgba)
          for (model::Visual& v : part.visuals) v.material = visual_of(v.geometry, o).material;
        out.parts.push_back(std::move(part));
      }
      if (out.collisions.empty() && o.collide) fail(o, rig_file, "the URDF '" + o.file.string() + "' has no <collision>: give collide: false to draw it only");
      return out;
    }
  }
  out.collisions.push_back(model::Collision{Eigen::Isometry3d::Identity(), g});
  ObjectPart part;
  if (!o.texture.empty()) {
    model::Geometry drawn;
    drawn.kind = model::Geometry::Kind::kMesh;
    drawn.mesh_file = o.texture;
    drawn.mesh = textured_box(o.box_size, o.texture);
    part.visuals.push_back(visual_of(drawn, o));
  } else {
    part.visuals.push_back(visual_of(g, o));
  }
  out.parts.push_back(std::move(part));
  return out;
}

sim::SceneBody scene_body(const SceneObject& o, const ObjectGeometry& geometry) {
  sim::SceneBody b;
  b.name = o.name;
  b.shapes = geometry.collisions;
  b.world_T_body = o.world_T_object;
  b.mass = o.mass;
  b.friction = o.friction;
  b.restitution = o.restitution;
  b.collide = o.collide;
  return b;
}

std::vector<ObjectGeometry> scene_geometry(const SceneConfig& scene, const std::vector<std::filesystem::path>& package_roots,
                                           const std::string& rig_file) {
  std::vector<ObjectGeometry> out;
  for (const SceneObject& o : scene.objects) out.push_back(object_geometry(o, package_roots, rig_file));
  return out;
}

SceneRenderModel scene_render_model(const model::RobotModel& robot, const std::vector<ObjectGeometry>& objects) {
  SceneRenderModel out;
  out.model = robot;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    for (const ObjectPart& part : objects[o].parts) {
      model::Link link;
      link.name = "scene object " + std::to_string(o);
      link.visuals = part.visuals;
      out.model.links.push_back(std::move(link));
      out.extras.push_back({static_cast<int>(o), part.object_T_part});
    }
  }
  return out;
}

void SceneRenderModel::poses(const std::vector<Eigen::Isometry3d>& robot_links, const std::vector<Eigen::Isometry3d>& world_T_objects,
                             std::vector<Eigen::Isometry3d>& out) const {
  out.assign(robot_links.begin(), robot_links.end());
  for (const Extra& e : extras) out.push_back(world_T_objects[e.object] * e.object_T_part);
}

void check_object_names(const SceneConfig& scene, const model::RobotModel& robot, const std::string& rig_file) {
  for (const SceneObject& o : scene.objects) {
    if (robot.has_link(o.name)) {
      throw ConfigError(rig_file, o.line, "scene.objects." + o.name,
                        "is also a link of the robot's URDF: the ground truth names both; rename the object");
    }
  }
}

}  // namespace eyehand::rig::simb
