// MuJoCo 2.2.2's off-screen renderer drawing the same URDF from the same camera poses:
// the peer in render_bench.cc. Only built when the mujoco::mujoco target exists.
//
// MuJoCo reads OBJ and STL but not COLLADA, keeps only the file name of each mesh
// (looked up in <compiler meshdir>), and its OBJ reader takes fewer triangles from our
// multi-group OBJ files than assimp does. So the URDF is rewritten into a scratch folder
// where every mesh (.obj, .stl and .dae alike) is an OBJ of exactly the triangles
// eyehand loaded from it: both renderers draw the same geometry. MuJoCo colours meshes by
// the URDF material. <mujoco><compiler meshdir=... balanceinertia="true"
// discardvisual="false"/></mujoco> is injected, and optionally a ground: a 16 m x 16 m
// box whose top is at z = 0, like our ground plane. Collision geoms are hidden so MuJoCo
// draws the visuals only, as we do.
#pragma once

#include "sim/render/camera.h"
#include "sim/render/egl_context.h"
#include "model/robot_model.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace eyehand::render::bench {

namespace fs = std::filesystem;

inline void write_obj(const model::TriangleMesh& mesh, const fs::path& file) {
  std::ofstream out(file);
  for (const auto& p : mesh.positions) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    out << "f " << mesh.indices[t] + 1 << " " << mesh.indices[t + 1] + 1 << " " << mesh.indices[t + 2] + 1 << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// Returns the path of the rewritten URDF inside `scratch`; `notes` says what was changed.
inline fs::path prepare_urdf_for_mujoco(const model::RobotModel& model, const fs::path& urdf,
                                        const fs::path& scratch, bool ground, std::string* notes) {
  fs::create_directories(scratch);
  std::ifstream in(urdf);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  std::map<fs::path, const model::TriangleMesh*> loaded;
  for (const auto& link : model.links) {
    for (const auto& v : link.visuals) {
      if (v.geometry.kind == model::Geometry::Kind::kMesh && v.geometry.mesh) {
        loaded[fs::weakly_canonical(v.geometry.mesh_file)] = v.geometry.mesh.get();
      }
    }
  }
  const std::regex filename_re("filename=\"([^\"]+)\"");
  std::string rewritten;
  std::size_t last = 0;
  int converted = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), filename_re); it != std::sregex_iterator(); ++it) {
    const fs::path source = fs::weakly_canonical(urdf.parent_path() / (*it)[1].str());
    const auto found = loaded.find(source);
    if (found == loaded.end()) throw std::runtime_error("mesh not loaded by eyehand: " + source.string());
    const std::string name = source.stem().string() + "_" + source.extension().string().substr(1) + ".obj";
    if (!fs::exists(scratch / name)) {
      write_obj(*found->second, scratch / name);
      ++converted;
    }
    rewritten += xml.substr(last, it->position(1) - last) + name;
    last = it->position(1) + it->length(1);
  }
  rewritten += xml.substr(last);
  *notes = std::to_string(converted) + " meshes (incl. .dae) as OBJ of eyehand's triangles";
  const std::size_t robot = rewritten.find("<robot");
  const std::size_t robot_end = rewritten.find('>', robot);
  if (robot == std::string::npos || robot_end == std::string::npos) {
    throw std::runtime_error(urdf.string() + ": no <robot> element");
  }
  rewritten.insert(robot_end + 1, "\n  <mujoco><compiler meshdir=\"" + scratch.string() +
                                      "\" balanceinertia=\"true\" discardvisual=\"false\"/></mujoco>\n");
  if (ground) {
    const std::string root = model.links[model.root_link].name;
    const std::size_t close = rewritten.rfind("</robot>");
    rewritten.insert(close,
                     "  <link name=\"bench_ground\"><visual><origin xyz=\"0 0 -0.005\"/><geometry><box size=\"16 16 "
                     "0.01\"/></geometry><material name=\"bench_ground_grey\"><color rgba=\"0.49 0.47 0.44 "
                     "1\"/></material></visual></link>\n  <joint name=\"bench_ground_joint\" type=\"fixed\"><parent "
                     "link=\"" + root + "\"/><child link=\"bench_ground\"/></joint>\n");
    *notes += ", ground box added";
  }
  const fs::path out = scratch / (ground ? "rig_ground_for_mujoco.urdf" : "rig_for_mujoco.urdf");
  std::ofstream(out) << rewritten;
  return out;
}

// MuJoCo's free camera matching a camera pose of ours (no roll: our heads only pan and tilt).
inline mjvCamera free_camera(const Eigen::Isometry3d& world_T_optical) {
  mjvCamera cam;
  cam.type = mjCAMERA_FREE;
  cam.fixedcamid = -1;
  cam.trackbodyid = -1;
  const Eigen::Vector3d forward = world_T_optical.linear().col(2);
  const double distance = 1.0;
  const Eigen::Vector3d lookat = world_T_optical.translation() + distance * forward;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = lookat[i];
  cam.distance = distance;
  cam.azimuth = std::atan2(forward.y(), forward.x()) * 180.0 / M_PI;
  cam.elevation = std::asin(std::clamp(forward.z(), -1.0, 1.0)) * 180.0 / M_PI;
  return cam;
}

class MujocoStereo {
 public:
  MujocoStereo(const model::RobotModel& model, const fs::path& urdf, const PinholeCamera& camera, bool ground)
      : context_(GlProfile::kCompatibility, effective_render_device({})), camera_(camera) {
    const fs::path scratch = fs::temp_directory_path() /
                             ("eyehand_mujoco_" + std::to_string(::getpid()) + (ground ? "_ground" : ""));
    scratch_ = scratch;
    const fs::path prepared = prepare_urdf_for_mujoco(model, urdf, scratch, ground, &notes_);
    char error[1000] = "";
    m_ = mj_loadXML(prepared.c_str(), nullptr, error, sizeof error);
    if (m_ == nullptr) throw std::runtime_error(std::string("MuJoCo could not load the URDF: ") + error);
    d_ = mj_makeData(m_);
    m_->vis.global.offwidth = camera.width;
    m_->vis.global.offheight = camera.height;
    m_->vis.global.fovy = static_cast<float>(2.0 * std::atan(0.5 * camera.height / camera.fy) * 180.0 / M_PI);
    m_->vis.quality.offsamples = 0;
    mjv_defaultOption(&opt_);
    // URDF import puts collision geoms (contype != 0) and visual geoms (contype 0) in one
    // model; draw only the group the visuals are in.
    int visual_group = -1, collision_group = -1;
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_contype[g] == 0 && m_->geom_conaffinity[g] == 0) visual_group = m_->geom_group[g];
      else collision_group = m_->geom_group[g];
    }
    if (visual_group >= 0 && visual_group != collision_group) {
      for (int i = 0; i < mjNGROUP; ++i) opt_.geomgroup[i] = (i == visual_group);
    } else {
      for (int g = 0; g < m_->ngeom; ++g) {
        if (m_->geom_contype[g] != 0 || m_->geom_conaffinity[g] != 0) m_->geom_rgba[4 * g + 3] = 0.0f;
      }
    }
    mjv_defaultPerturb(&pert_);
    mjv_defaultScene(&scn_);
    mjv_makeScene(m_, &scn_, 2000);
    scn_.flags[mjRND_SHADOW] = 0;
    scn_.flags[mjRND_REFLECTION] = 0;
    scn_.flags[mjRND_SKYBOX] = 0;
    mjr_defaultContext(&con_);
    mjr_makeContext(m_, &con_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: no off-screen buffer");
    rgb_.resize(3 * camera.width * camera.height);
  }
  ~MujocoStereo() {
    context_.make_current();
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    mj_deleteData(d_);
    mj_deleteModel(m_);
    std::error_code ec;
    fs::remove_all(scratch_, ec);
  }
  MujocoStereo(const MujocoStereo&) = delete;
  MujocoStereo& operator=(const MujocoStereo&) = delete;

  // Joint positions by joint name (our movable joints), then forward kinematics.
  void set_joints(const model::RobotModel& model, const std::vector<int>& movable, const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < movable.size(); ++i) {
      const int id = mj_name2id(m_, mjOBJ_JOINT, model.joints[movable[i]].name.c_str());
      if (id >= 0) d_->qpos[m_->jnt_qposadr[id]] = q[static_cast<Eigen::Index>(i)];
    }
    mj_kinematics(m_, d_);
  }

  // One stereo pair: scene update once, then render + read back each eye (RGB, bottom-up).
  void render(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right, std::vector<unsigned char>* left_rgb,
              std::vector<unsigned char>* right_rgb) {
    context_.make_current();
    const mjrRect viewport{0, 0, camera_.width, camera_.height};
    mjvCamera cam = free_camera(left);
    mjv_updateScene(m_, d_, &opt_, &pert_, &cam, mjCAT_ALL, &scn_);
    mjr_render(viewport, &scn_, &con_);
    mjr_readPixels(left_rgb ? left_rgb->data() : rgb_.data(), nullptr, viewport, &con_);
    cam = free_camera(right);
    mjv_updateCamera(m_, d_, &cam, &scn_);
    mjr_render(viewport, &scn_, &con_);
    mjr_readPixels(right_rgb ? right_rgb->data() : rgb_.data(), nullptr, viewport, &con_);
  }

  const std::string& notes() const { return notes_; }
  const EglContext& context() const { return context_; }

 private:
  EglContext context_;
  PinholeCamera camera_;
  fs::path scratch_;
  std::string notes_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  mjvOption opt_;
  mjvPerturb pert_;
  mjvScene scn_;
  mjrContext con_;
  std::vector<unsigned char> rgb_;
};

}  // namespace eyehand::render::bench
