// Something that watches a hand-eye run while it happens, such as the live viewer of
// `eyehand train --serve` (tools/serve/). The loop calls it; it only reads.
#pragma once

namespace eyehand::rig {
class Rig;
struct Observation;
}  // namespace eyehand::rig

namespace eyehand::protocols {

struct TickView;

class TickObserver {
 public:
  virtual ~TickObserver() = default;
  // After every HandEyeLoop::tick, on the loop's thread: the rig (to read its joint
  // groups' commands; an observer must neither write, step nor read cameras, so that a
  // watched run is the run it would have been), the tick's observation (its images are
  // valid during the call only: clone to keep them) and what the tick measured.
  virtual void on_tick(rig::Rig& rig, const rig::Observation& observation, const TickView& view) = 0;
};

}  // namespace eyehand::protocols
