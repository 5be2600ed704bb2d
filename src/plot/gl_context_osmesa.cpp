// The OSMesa back end of plot::GlContext (gl_context.hpp). Only OSMesa is
// linked: libGL beside it would take over the gl* symbols.
#include "plot/gl_context.hpp"

#include "plot/gl.hpp"
#include <GL/osmesa.h>

#include <stdexcept>

namespace plot {

struct GlContext::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;   // RGBA, rows bottom-up as OSMesa writes them
    int width = 0, height = 0;
    std::string backend = "OSMesa";
};

GlContext::GlContext(int major, int minor) : impl_(new Impl) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 0,
                              OSMESA_STENCIL_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, major,
                              OSMESA_CONTEXT_MINOR_VERSION, minor,
                              0};
    impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!impl_->context)
        throw std::runtime_error("figure renderer: cannot create an OpenGL " + std::to_string(major) + "." +
                                 std::to_string(minor) +
                                 " core profile context with OSMesa (is libosmesa6 installed, and GALLIUM_DRIVER "
                                 "unset or llvmpipe?)");
    begin(1, 1);   // current, so that the shaders can compile
}

GlContext::~GlContext() {
    if (impl_->context) OSMesaDestroyContext(impl_->context);
}

void GlContext::begin(int width, int height) {
    impl_->buffer.assign(std::size_t(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
        throw std::runtime_error("figure renderer: cannot bind a " + std::to_string(width) + "x" +
                                 std::to_string(height) + " buffer");
    impl_->width = width;
    impl_->height = height;
}

const std::vector<unsigned char>& GlContext::read() {
    glFinish();   // OSMesa has drawn into our buffer only once this returns
    return impl_->buffer;
}

const std::string& GlContext::backend() const { return impl_->backend; }

}  // namespace plot
