#include "sim/render/framebuffer.h"

#include <stdexcept>
#include <string>

namespace eyehand::render {
namespace {

void attach(GLuint fbo, GLuint color, GLuint depth, int w, int h, int samples) {
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("off-screen framebuffer " + std::to_string(w) + "x" +
                             std::to_string(h) + " (" + std::to_string(samples) +
                             " samples) incomplete, status " + std::to_string(status));
  }
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int msaa_samples)
    : width_(width), height_(height), samples_(msaa_samples) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Framebuffer size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  }
  draw_fbo_ = make_framebuffer();
  draw_color_ = make_renderbuffer();
  draw_depth_ = make_renderbuffer();
  attach(draw_fbo_.get(), draw_color_.get(), draw_depth_.get(), width, height, samples_);
  if (samples_ > 0) {
    resolve_fbo_ = make_framebuffer();
    resolve_color_ = make_renderbuffer();
    resolve_depth_ = make_renderbuffer();
    attach(resolve_fbo_.get(), resolve_color_.get(), resolve_depth_.get(), width, height, 0);
  }
  check_gl("creating the off-screen framebuffer");
}

void Framebuffer::bind_for_drawing() const { glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get()); }

void Framebuffer::resolve() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
}

void Framebuffer::read_rgba(int x, int y, int w, int h, cv::Mat& rgba) {
  if (samples_ > 0) {
    resolve();
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
  }
  rgba.create(h, w, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(rgba.step[0] / 4));
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  // GL_RGBA matches the renderbuffer's layout: on Mesa a plain copy, several times
  // faster than GL_BGRA or GL_BGR.
  glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  check_gl("reading back the colour buffer");
}

void Framebuffer::read_depth(int x, int y, int w, int h, cv::Mat& depth) {
  if (samples_ > 0) {
    resolve();
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
  }
  depth.create(h, w, CV_32FC1);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(depth.step[0] / 4));
  glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  check_gl("reading back the depth buffer");
}

}  // namespace eyehand::render
