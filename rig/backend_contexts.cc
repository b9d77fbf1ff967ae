#include "rig/backend_contexts.h"

#include "rig/seed.h"

namespace eyehand::rig {

BackendContext make_backend_context(const RigConfig& rig, const std::string& backend) {
  BackendContext ctx;
  ctx.backend_name = backend;
  const auto it = rig.backends.find(backend);
  ctx.params = it != rig.backends.end() ? it->second
                                        : Params(YAML::Node(), rig.source, "backends." + backend, rig.base_dir);
  ctx.params.accept("step_deadline");  // the rig's (Rig::step), the same for every backend
  ctx.rig_file = rig.source;
  ctx.model = rig.model;
  ctx.model_attachments = rig.attachments;
  ctx.model_base = rig.base;
  ctx.model_fixed_joints = rig.fixed_joints;
  ctx.home = rig.home;
  ctx.model_package_path = rig.package_path;
  ctx.seed = derive_seed(rig.seed, "backend:" + backend);
  ctx.tick_seconds = rig.tick_seconds;
  return ctx;
}

ComponentContext make_component_context(const RigConfig& rig, const ComponentConfig& component) {
  ComponentContext ctx;
  ctx.name = component.name;
  ctx.kind = component.kind;
  ctx.params = component.params;
  ctx.params.accept("backend");
  ctx.params.accept("kind");
  // The step limit is the rig's, applied identically to every backend (Rig::configure).
  if (component.kind == ComponentKind::kJointGroup) ctx.params.accept("max_velocity");
  ctx.seed = derive_seed(rig.seed, component.name);
  return ctx;
}

}  // namespace eyehand::rig
