// URDF -> RobotModel: structural checks (urdf_checks.cc), then urdfdom's parser,
// then conversion into our flat, index-based model with meshes loaded.
//
// Mimic joints: the <mimic> element is ignored; a mimicking joint is an ordinary
// independent joint of its own type (the controller may command it to follow).
#include "model/input_file.h"
#include "model/package_path.h"
#include "model/robot_model.h"
#include "model/urdf_checks.h"

#include <urdf_parser/urdf_parser.h>
#ifdef EYEHAND_HAVE_CONSOLE_BRIDGE
#include <console_bridge/console.h>
#endif

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace eyehand::model {
namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

#ifdef EYEHAND_HAVE_CONSOLE_BRIDGE
// Collects urdfdom's console messages while it parses, so a rejection can say why.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors.empty()) errors += "; ";
      errors += text;
    }
  }
  std::string errors;
};
#endif

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const std::string& label) {
  static std::mutex mutex;  // console_bridge's handler is process-wide
  std::lock_guard lock(mutex);
  urdf::ModelInterfaceSharedPtr model;
  std::string why;
#ifdef EYEHAND_HAVE_CONSOLE_BRIDGE
  CapturingOutput capture;
  console_bridge::useOutputHandler(&capture);
#endif
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    why = e.what();
  }
#ifdef EYEHAND_HAVE_CONSOLE_BRIDGE
  console_bridge::restorePreviousOutputHandler();
  if (why.empty()) why = capture.errors;
#endif
  if (!model) {
    throw std::runtime_error(label + ": urdfdom rejected the file" + (why.empty() ? "" : ": " + why));
  }
  return model;
}

// urdfdom's links own their children (Link::child_links), so the last owner of a
// chain's root would free the chain one nested destructor per link: thousands of
// frames deep. Dropping those references first frees each link from the map alone.
struct ChildLinksReleaser {
  urdf::ModelInterface& model;
  ~ChildLinksReleaser() {
    for (auto& entry : model.links_) {
      if (entry.second) entry.second->child_links.clear();
    }
  }
};

struct Converter {
  const urdf::ModelInterface& in;
  const UrdfOutline& outline;
  fs::path base_dir;
  std::string label;
  const ModelLoadOptions& options;
  RobotModel out;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(label + ": " + what); }

  Geometry geometry(const urdf::Geometry& g, const std::string& where) {
    Geometry out_g;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        out_g.kind = Geometry::Kind::kBox;
        out_g.box_size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        if ((out_g.box_size.array() <= 0).any()) fail(where + ": box size must be positive");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        out_g.kind = Geometry::Kind::kCylinder;
        out_g.radius = c.radius;
        out_g.length = c.length;
        if (c.radius <= 0 || c.length <= 0) fail(where + ": cylinder radius and length must be positive");
        break;
      }
      case urdf::Geometry::SPHERE: {
        out_g.kind = Geometry::Kind::kSphere;
        out_g.radius = static_cast<const urdf::Sphere&>(g).radius;
        if (out_g.radius <= 0) fail(where + ": sphere radius must be positive");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        out_g.kind = Geometry::Kind::kMesh;
        out_g.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        try {
          out_g.mesh_file = resolve_mesh_path(m.filename, base_dir, options.package_roots);
          if (options.load_meshes) out_g.mesh = load_mesh(out_g.mesh_file);
        } catch (const std::exception& e) {
          fail(where + ": " + e.what());
        }
        break;
      }
    }
    return out_g;
  }

  static std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
  }

  // As Drake checks a rotational inertia: finite, its principal moments non-negative
  // and each at most the sum of the other two (a rigid body's mass distribution allows
  // nothing else). A simulator would otherwise "repair" it without a word.
  void check_inertia(const std::string& link, const Eigen::Matrix3d& inertia) {
    if (!inertia.allFinite()) fail("link '" + link + "': <inertia> has a value that is not finite");
    const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();  // ascending
    const double scale = std::max(std::abs(m[2]), 1e-12);
    const std::string moments = "(" + number(m[0]) + ", " + number(m[1]) + ", " + number(m[2]) + ") kg m^2";
    if (m[0] < -1e-9 * scale) {
      fail("link '" + link + "': <inertia> is not positive semi-definite: principal moments " + moments +
           " (ixx, iyy, izz and the products must describe a real mass distribution)");
    }
    if (m[0] + m[1] < m[2] - 1e-6 * scale) {
      fail("link '" + link + "': <inertia> breaks the triangle inequality: principal moments " + moments +
           ", the largest exceeds the sum of the other two");
    }
  }

  // Links and joints in document order, depth first, as a recursion would visit them,
  // but with a stack of its own: a URDF's chain may be thousands of links long.
  void add_tree(const urdf::Link& root) {
    std::map<std::string, std::size_t> doc_index;
    for (std::size_t i = 0; i < outline.joint_names.size(); ++i) doc_index.emplace(outline.joint_names[i], i);
    struct Pending {
      const urdf::Link* link;
      const urdf::Joint* parent_joint;  // null for the root
      int parent_link;
    };
    std::vector<Pending> stack{{&root, nullptr, -1}};
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      int joint_index = -1;
      if (next.parent_joint) {
        joint_index = add_joint(*next.parent_joint, next.parent_link);
        out.links[next.parent_link].child_joints.push_back(joint_index);
        out.joints[joint_index].child_link = static_cast<int>(out.links.size());
      }
      const int index = add_link(*next.link, joint_index);
      std::vector<urdf::JointSharedPtr> children = next.link->child_joints;
      std::sort(children.begin(), children.end(),
                [&](const auto& a, const auto& b) { return doc_index[a->name] < doc_index[b->name]; });
      for (auto j = children.rbegin(); j != children.rend(); ++j) {  // the first child on top
        const auto child = in.getLink((*j)->child_link_name);
        if (!child) fail("joint '" + (*j)->name + "': child link '" + (*j)->child_link_name + "' does not exist");
        stack.push_back({child.get(), j->get(), index});
      }
    }
  }

  int add_link(const urdf::Link& l, int parent_joint) {
    Link link;
    link.name = l.name;
    link.parent_joint = parent_joint;
    if (l.inertial) {
      Inertial inertial;
      inertial.mass = l.inertial->mass;
      inertial.origin = to_isometry(l.inertial->origin);
      const auto& i = *l.inertial;
      inertial.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      if (!(inertial.mass >= 0) || !std::isfinite(inertial.mass)) {
        fail("link '" + l.name + "': <inertial> mass " + number(inertial.mass) + " must be finite and non-negative (kg)");
      }
      check_inertia(l.name, inertial.inertia);
      link.inertial = inertial;
    }
    for (std::size_t k = 0; k < l.visual_array.size(); ++k) {
      const auto& v = *l.visual_array[k];
      if (!v.geometry) fail("link '" + l.name + "': visual without geometry");
      Visual visual;
      visual.origin = to_isometry(v.origin);
      visual.geometry = geometry(*v.geometry, "link '" + l.name + "': visual " + std::to_string(k));
      if (v.material) {
        Material m;
        m.name = v.material->name.empty() ? v.material_name : v.material->name;
        const auto& c = v.material->color;
        m.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
        m.emissive = m.name.rfind("led", 0) == 0;
        visual.material = m;
      }
      link.visuals.push_back(std::move(visual));
    }
    for (std::size_t k = 0; k < l.collision_array.size(); ++k) {
      const auto& c = *l.collision_array[k];
      if (!c.geometry) fail("link '" + l.name + "': collision without geometry");
      Collision collision;
      collision.origin = to_isometry(c.origin);
      collision.geometry = geometry(*c.geometry, "link '" + l.name + "': collision " + std::to_string(k));
      link.collisions.push_back(std::move(collision));
    }
    out.links.push_back(std::move(link));
    return static_cast<int>(out.links.size()) - 1;
  }

  int add_joint(const urdf::Joint& j, int parent_link) {
    Joint joint;
    joint.name = j.name;
    joint.parent_link = parent_link;
    joint.origin = to_isometry(j.parent_to_joint_origin_transform);
    const std::string where = "joint '" + j.name + "'";
    switch (j.type) {
      case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
      case urdf::Joint::FIXED: joint.type = JointType::kFixed; break;
      default: fail(where + ": unsupported joint type");
    }
    if (joint.movable()) {
      Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
      if (axis.norm() < 1e-9) fail(where + ": <axis> has zero length");
      joint.axis = axis.normalized();
    }
    if (j.limits) {
      joint.lower = j.limits->lower;
      joint.upper = j.limits->upper;
      joint.effort = j.limits->effort;
      joint.velocity = j.limits->velocity;
    }
    if (joint.type == JointType::kContinuous) {
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    }
    if (joint.movable() && joint.type != JointType::kContinuous && !(joint.lower <= joint.upper)) {
      fail(where + ": <limit> lower " + std::to_string(joint.lower) + " is above upper " +
           std::to_string(joint.upper));
    }
    if (joint.movable() && joint.effort < 0) fail(where + ": negative effort limit");
    if (j.dynamics) {
      joint.damping = j.dynamics->damping;
      joint.friction = j.dynamics->friction;
    }
    out.joints.push_back(joint);
    return static_cast<int>(out.joints.size()) - 1;
  }
};

}  // namespace

RobotModel parse_urdf(const std::string& xml, const fs::path& base_dir, const std::string& label,
                      const ModelLoadOptions& options) {
  const UrdfOutline outline = check_urdf_structure(xml, label);
  const urdf::ModelInterfaceSharedPtr parsed = parse_with_urdfdom(xml, label);
  const ChildLinksReleaser release_first{*parsed};
  const auto root = parsed->getRoot();
  if (!root) throw std::runtime_error(label + ": no root link");

  Converter converter{*parsed, outline, base_dir, label, options, {}};
  converter.out.name = parsed->getName();
  converter.add_tree(*root);
  converter.out.root_link = 0;
  if (converter.out.links.size() != outline.link_names.size()) {
    throw std::runtime_error(label + ": some links are not connected to root link '" + root->name + "'");
  }
  return std::move(converter.out);
}

RobotModel load_urdf(const fs::path& file, const ModelLoadOptions& options) {
  const std::string xml = read_input_file(file, InputKind::kUrdf);
  RobotModel model = parse_urdf(xml, file.parent_path(), file.string(), options);
  std::error_code ec;
  model.source_file = fs::absolute(file, ec);
  if (ec) model.source_file = file;
  return model;
}

}  // namespace eyehand::model
