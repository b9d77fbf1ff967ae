// Turns a RobotModel's visual geometry into GPU mesh ranges and per-link draw items.
#pragma once

#include "sim/render/gpu_mesh.h"
#include "sim/render/shader_program.h"
#include "model/robot_model.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <vector>

namespace eyehand::render {

struct DrawItem {
  int link = -1;                                               // index into model.links
  Eigen::Isometry3d link_T_geometry = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();             // mesh scale (1 for primitives)
  MeshRange range;
  ShadeMode mode = ShadeMode::kLit;
  bool closed = true;  // consistently wound closed surface: back faces may be culled
  int texture = -1;    // index into the images build_scene_geometry lists; -1: none
};

// True when `mesh` is a closed surface whose triangles all wind counter-clockwise seen
// from outside (each edge shared by exactly two triangles in opposite directions, and a
// positive enclosed volume): then back faces can be culled without opening holes.
bool is_closed_outward(const CpuMesh& mesh);

// Default colour of visuals without a material.
inline const Eigen::Vector4d kDefaultVisualRgba{0.7, 0.7, 0.7, 1.0};

// Adds every link's visuals to `builder`. Meshes use their per-vertex file colours when
// the file had them, else the URDF material colour; a mesh's textured triangles become
// items of their own, drawn with the image `images` lists at their `texture` index
// (each image once). Throws std::invalid_argument naming the link when a mesh visual
// was not loaded (ModelLoadOptions::load_meshes = false) or a primitive has a
// non-positive size.
std::vector<DrawItem> build_scene_geometry(const model::RobotModel& model, GpuMeshBuilder& builder,
                                           std::vector<std::filesystem::path>& images);

}  // namespace eyehand::render
