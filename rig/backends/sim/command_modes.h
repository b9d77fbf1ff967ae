// Velocity and effort commands on the simulated rig (JointGroup's command modes). The plant
// takes torques already: an effort joint gets its commanded torque at every physics step
// in place of its servo's; a velocity joint's servo target moves on at the commanded
// velocity each tick, within the joint's limits. Position joints are servoed as before.
#pragma once

#include "rig/backends/sim/sim_world.h"

namespace eyehand::rig::simb {

// One tick of physics with the command modes applied (SimBackend::step). Throws as the
// physics does.
void step_with_command_modes(SimShared& shared);

}  // namespace eyehand::rig::simb
