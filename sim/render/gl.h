// OpenGL declarations for the renderer's own .cc files. No loader is needed: glvnd's
// libOpenGL exports the whole core API, so the prototypes are declared directly.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
