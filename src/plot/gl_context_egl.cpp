// The EGL back end of plot::GlContext (gl_context.hpp): a desktop OpenGL
// core context with no window system and no surface, drawing into a
// framebuffer object. Mesa's own platform for that is "surfaceless"
// (EGL_MESA_platform_surfaceless); where it is missing the context is asked
// of an EGL device (EGL_EXT_platform_device), a software one first. Linked
// with libEGL and libOpenGL (glvnd), never with OSMesa.
#include "plot/gl_context.hpp"

#include "plot/gl.hpp"
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace plot {
namespace {

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string egl_error() {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string("EGL error ") + code;
}

}  // namespace

struct GlContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    GLuint framebuffer = 0, colour = 0;
    int width = 0, height = 0;
    std::vector<unsigned char> pixels;
    std::string backend;

    // Initialises `d` and makes a current core context on it, or says why not.
    std::string try_display(EGLDisplay d, int major, int minor) {
        if (d == EGL_NO_DISPLAY) return "no display";
        EGLint egl_major = 0, egl_minor = 0;
        if (!eglInitialize(d, &egl_major, &egl_minor)) return "eglInitialize: " + egl_error();
        const char* extensions = eglQueryString(d, EGL_EXTENSIONS);
        if (!has_extension(extensions, "EGL_KHR_surfaceless_context") ||
            !has_extension(extensions, "EGL_KHR_no_config_context")) {
            eglTerminate(d);
            return "no EGL_KHR_surfaceless_context or EGL_KHR_no_config_context";
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            eglTerminate(d);
            return "no desktop OpenGL: " + egl_error();
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        const EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
        if (c == EGL_NO_CONTEXT) {
            eglTerminate(d);
            return "no OpenGL " + std::to_string(major) + "." + std::to_string(minor) + " core context: " + egl_error();
        }
        if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
            eglDestroyContext(d, c);
            eglTerminate(d);
            return "eglMakeCurrent: " + egl_error();
        }
        display = d;
        context = c;
        return "";
    }
};

GlContext::GlContext(int major, int minor) : impl_(new Impl) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::string tried;
    // 1. Mesa's surfaceless platform.
    if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless")) {
        const std::string why = impl_->try_display(
            get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), major, minor);
        if (why.empty()) impl_->backend = "EGL, surfaceless platform";
        else tried += "surfaceless platform: " + why;
    } else {
        tried += "surfaceless platform: not offered";
    }
    // 2. A device: the software one (Mesa's llvmpipe) first, then any.
    if (impl_->backend.empty()) {
        auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        auto query_device_string =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (get_platform_display && query_devices && query_device_string &&
            has_extension(client, "EGL_EXT_platform_device") && query_devices(16, devices, &count) && count > 0) {
            for (int software_first = 1; software_first >= 0 && impl_->backend.empty(); --software_first)
                for (EGLint k = 0; k < count && impl_->backend.empty(); ++k) {
                    const bool software =
                        has_extension(query_device_string(devices[k], EGL_EXTENSIONS), "EGL_MESA_device_software");
                    if (software != bool(software_first)) continue;
                    const std::string why = impl_->try_display(
                        get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[k], nullptr), major, minor);
                    if (why.empty())
                        impl_->backend = "EGL, device " + std::to_string(k) + (software ? " (software)" : "");
                    else tried += "; device " + std::to_string(k) + ": " + why;
                }
        } else {
            tried += "; devices: none offered";
        }
    }
    if (impl_->backend.empty())
        throw std::runtime_error("figure renderer: cannot create an OpenGL " + std::to_string(major) + "." +
                                 std::to_string(minor) + " core profile context with EGL (" + tried +
                                 "; are libegl1, libegl-mesa0 and libgl1-mesa-dri installed?)");
    // No default framebuffer without a surface: draw into one of ours.
    glGenFramebuffers(1, &impl_->framebuffer);
    glGenRenderbuffers(1, &impl_->colour);
    begin(1, 1);
}

GlContext::~GlContext() {
    if (impl_->context != EGL_NO_CONTEXT) {
        glDeleteRenderbuffers(1, &impl_->colour);
        glDeleteFramebuffers(1, &impl_->framebuffer);
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(impl_->display, impl_->context);
        eglTerminate(impl_->display);
    }
}

void GlContext::begin(int width, int height) {
    if (width != impl_->width || height != impl_->height) {
        glBindRenderbuffer(GL_RENDERBUFFER, impl_->colour);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl_->colour);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("figure renderer: cannot make a " + std::to_string(width) + "x" +
                                     std::to_string(height) + " framebuffer");
        impl_->width = width;
        impl_->height = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer);
}

const std::vector<unsigned char>& GlContext::read() {
    impl_->pixels.resize(std::size_t(impl_->width) * impl_->height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_UNSIGNED_BYTE, impl_->pixels.data());
    return impl_->pixels;
}

const std::string& GlContext::backend() const { return impl_->backend; }

}  // namespace plot
