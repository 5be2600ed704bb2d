// Lesson 01 (support): the OpenGL declarations the canvas calls. The core
// profile's entry points are called directly (no loader): the back end's
// library exports them all, libOSMesa for OSMesa, libOpenGL for EGL.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
