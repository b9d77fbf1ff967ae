// An off-screen render target: RGBA8 colour and 32-bit float depth renderbuffers,
// optionally multisampled (then resolved into a single-sample copy before reading).
#pragma once

#include "sim/render/gl_handle.h"

#include <opencv2/core.hpp>

namespace eyehand::render {

class Framebuffer {
 public:
  // Throws std::invalid_argument for a non-positive size and std::runtime_error when
  // the framebuffer is incomplete. Requires a current GL context.
  Framebuffer(int width, int height, int msaa_samples);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  void bind_for_drawing() const;

  // Reads the rectangle (x, y, w, h) of the colour buffer into `rgba` (CV_8UC4, h x w,
  // reallocated if needed). Framebuffer row j lands in Mat row j.
  void read_rgba(int x, int y, int w, int h, cv::Mat& rgba);
  // The same for the depth buffer: CV_32FC1 with raw [0, 1] depth-buffer values.
  void read_depth(int x, int y, int w, int h, cv::Mat& depth);

 private:
  void resolve();  // multisampled -> single-sample copy
  int width_, height_, samples_;
  GlFramebuffer draw_fbo_;
  GlRenderbuffer draw_color_, draw_depth_;
  GlFramebuffer resolve_fbo_;  // only when multisampled
  GlRenderbuffer resolve_color_, resolve_depth_;
};

}  // namespace eyehand::render
