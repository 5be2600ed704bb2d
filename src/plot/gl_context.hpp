// Lesson 01 (support): the OpenGL context the canvas draws with, off screen
// and on the CPU (Mesa's llvmpipe). One small file per back end defines it,
// and CMake compiles one (SPH_RENDER_BACKEND):
//
//   gl_context_osmesa.cpp  OSMesa, which renders into a buffer of ours; the
//                          first choice where it is installed (Mesa until 25.0)
//   gl_context_egl.cpp     EGL with no window system (Mesa's surfaceless
//                          platform, or else a software device), rendering
//                          into a framebuffer object: what replaces OSMesa
//                          from Mesa 25.1 on
//
// Everything above it (shaders, text, PNG) is the same for both.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace plot {

class GlContext {
public:
    // A context with OpenGL major.minor core profile, made current. Throws
    // std::runtime_error, in one line saying what was tried, when none can
    // be made.
    GlContext(int major, int minor);
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes a width x height RGBA target the one drawn into.
    void begin(int width, int height);
    // Its pixels once everything is drawn: RGBA, rows bottom-up (GL's order).
    const std::vector<unsigned char>& read();
    // The back end, and for EGL the platform and device it found.
    const std::string& backend() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace plot
