#include "rig/backends/sim/scene_view.h"

#include "rig/backends/sim/scene_settings.h"
#include "rig/seed.h"

#include <stdexcept>

namespace eyehand::rig::simb {

SceneView::SceneView(Rig& rig, const render::RenderOptions* options) : rig_(rig), robot_(rig.model()) {
  if (!rig.ground_truth()) {
    throw std::runtime_error("rig '" + rig.config().name + "' has no simulator (ground truth): only a simulated scene can be drawn from anywhere");
  }
  const auto sim = rig.config().backends.find("sim");
  const SceneSettings settings = sim != rig.config().backends.end()
                                     ? read_scene_settings(sim->second, derive_seed(rig.config().seed, "backend:sim"))
                                     : SceneSettings{};
  render::RenderOptions drawn = options ? *options : settings.render;
  if (!options) drawn.noise_stddev = 0.0;  // a person's view is clean
  target_radius_ = settings.target_radius;
  target_rgba_ = settings.target_rgba;
  scene_ = scene_render_model(*robot_, scene_geometry(rig.config().scene, rig.config().package_path, rig.config().source));
  renderer_ = std::make_unique<render::Renderer>(scene_.model, drawn);
}

void SceneView::refresh() {
  if (!rig_.ground_truth()) throw std::runtime_error("scene view: rig '" + rig_.config().name + "' is no longer configured");
  const GroundTruth& truth = *rig_.ground_truth();
  auto pose_of = [&](const std::string& name) {
    Eigen::Isometry3d pose;
    if (const Status s = truth.link_pose(name, pose); !s) throw std::runtime_error("scene view: " + s.to_string());
    return pose;
  };
  links_.resize(robot_->links.size());
  for (std::size_t l = 0; l < links_.size(); ++l) links_[l] = pose_of(robot_->links[l].name);
  const auto& objects = rig_.config().scene.objects;
  objects_.resize(objects.size());
  for (std::size_t o = 0; o < objects.size(); ++o) objects_[o] = pose_of(objects[o].name);
  scene_.poses(links_, objects_, drawn_);
  const TargetPlacer* placer = rig_.target_placer();
  if (placer && placer->position()) {
    renderer_->set_marker("target", *placer->position(), target_radius_, target_rgba_, true);
  } else {
    renderer_->remove_marker("target");
  }
}

cv::Mat SceneView::render(const render::PinholeCamera& camera, const Eigen::Isometry3d& world_T_optical) {
  refresh();
  return renderer_->render_color(camera, world_T_optical, drawn_);
}

}  // namespace eyehand::rig::simb
