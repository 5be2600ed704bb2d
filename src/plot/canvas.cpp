#include "plot/canvas.hpp"

#include "plot/gl.hpp"
#include "plot/gl_context.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace plot {
namespace {

const char* vertex_source = R"(#version 330 core
layout(location = 0) in vec2 position;   // pixels, y down
layout(location = 1) in float across;    // lines: signed distance from the centre line, pixels
uniform vec2 viewport;
uniform float point_size;
out float distance_across;
void main() {
    distance_across = across;
    gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y, 0.0, 1.0);
    gl_PointSize = point_size;
}
)";

// Markers and lines: coverage falls from 1 to 0 over one pixel at the edge,
// which anti-aliases without multisampling. marker_shape: 0 none (lines and
// fills), 1 a disc, 2 a square, 3 a diamond, 4 and 5 a triangle pointing up
// and down (gl_PointCoord's y runs down); each edge at its distance from the
// centre in pixels, p.
const char* fragment_source = R"(#version 330 core
uniform vec4 colour;
uniform int marker_shape;
uniform float point_size;
uniform float half_width;                // lines only; 0 for fills and markers
in float distance_across;
out vec4 fragment;
void main() {
    float coverage = 1.0;
    if (half_width > 0.0) coverage = clamp(half_width + 0.5 - abs(distance_across), 0.0, 1.0);
    if (marker_shape == 1) {
        float d = length(gl_PointCoord - vec2(0.5)) * point_size;
        coverage = clamp(0.5 * point_size - d, 0.0, 1.0);  // 1/2 at radius (point_size - 1) / 2
        if (coverage <= 0.0) discard;
    } else if (marker_shape >= 2) {
        vec2 p = (gl_PointCoord - vec2(0.5)) * point_size;
        float r = 0.5 * point_size - 0.5;   // the disc's radius
        float d;                            // signed distance outside the shape
        if (marker_shape == 2) d = max(abs(p.x), abs(p.y)) - 0.85 * r;
        else if (marker_shape == 3) d = (abs(p.x) + abs(p.y)) * 0.7071 - 0.8 * r;
        else {
            float s = marker_shape == 4 ? 1.0 : -1.0;   // up: the flat edge below (larger y)
            d = max(s * p.y - 0.5 * r, max(dot(p, vec2(0.866, -0.5 * s)), dot(p, vec2(-0.866, -0.5 * s))) - 0.5 * r);
            d = d - 0.1 * r;
        }
        coverage = clamp(0.5 - d, 0.0, 1.0);
        if (coverage <= 0.0) discard;
    }
    fragment = vec4(colour.rgb, colour.a * coverage);
}
)";

GLuint compile(GLenum kind, const char* source) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("figure renderer: shader does not compile: ") + log);
    }
    return s;
}

}  // namespace

struct Canvas::Impl {
    std::unique_ptr<GlContext> context;
    int width = 0, height = 0;
    GLuint program = 0, vao = 0, vbo = 0;
    GLint u_viewport = -1, u_colour = -1, u_shape = -1, u_size = -1, u_half_width = -1;
    std::string renderer;
};

const std::string& Canvas::renderer() const { return impl_->renderer; }

Canvas& Canvas::get() {
    static Canvas canvas(3, 3);
    return canvas;
}

std::unique_ptr<Canvas> Canvas::create(int major, int minor) {
    return std::unique_ptr<Canvas>(new Canvas(major, minor));
}

Canvas::Canvas(int major, int minor) : impl_(new Impl) {
    impl_->context = std::make_unique<GlContext>(major, minor);
    impl_->width = impl_->height = 1;
    const auto gl_string = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    impl_->renderer = impl_->context->backend() + "; " + gl_string(GL_RENDERER) + "; " + gl_string(GL_VERSION);
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
    impl_->program = glCreateProgram();
    glAttachShader(impl_->program, vs);
    glAttachShader(impl_->program, fs);
    glLinkProgram(impl_->program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(impl_->program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("figure renderer: shader program does not link");
    impl_->u_viewport = glGetUniformLocation(impl_->program, "viewport");
    impl_->u_colour = glGetUniformLocation(impl_->program, "colour");
    impl_->u_shape = glGetUniformLocation(impl_->program, "marker_shape");
    impl_->u_size = glGetUniformLocation(impl_->program, "point_size");
    impl_->u_half_width = glGetUniformLocation(impl_->program, "half_width");
    glGenVertexArrays(1, &impl_->vao);  // core profile draws need a bound VAO
    glBindVertexArray(impl_->vao);
    glGenBuffers(1, &impl_->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
    // Vertices are (x, y, across): three floats.
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 3 * sizeof(float), (void*)(2 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glUseProgram(impl_->program);
    glEnable(GL_BLEND);
    // Colour blends over the background; alpha accumulates so that the buffer
    // stays opaque where the background was.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_PROGRAM_POINT_SIZE);
}

Canvas::~Canvas() = default;

void Canvas::begin(int width, int height, Rgba background) {
    impl_->context->begin(width, height);
    impl_->width = width;
    impl_->height = height;
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUniform2f(impl_->u_viewport, float(width), float(height));
}

void Canvas::draw(unsigned mode, const std::vector<float>& xya, Rgba colour, float size, int shape,
                  float half_width) {
    if (xya.size() < 3) return;
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xya.size() * sizeof(float)), xya.data(), GL_STREAM_DRAW);
    glUniform4f(impl_->u_colour, colour.r, colour.g, colour.b, colour.a);
    glUniform1i(impl_->u_shape, shape);
    glUniform1f(impl_->u_size, size);
    glUniform1f(impl_->u_half_width, half_width);
    glDrawArrays(mode, 0, GLsizei(xya.size() / 3));
}

namespace {

// (x, y) pairs to (x, y, 0) vertices.
std::vector<float> with_zero_across(const std::vector<float>& xy) {
    std::vector<float> out;
    out.reserve(xy.size() / 2 * 3);
    for (std::size_t k = 0; k + 1 < xy.size(); k += 2) {
        out.push_back(xy[k]);
        out.push_back(xy[k + 1]);
        out.push_back(0.0f);
    }
    return out;
}

// A polyline as one triangle strip: each vertex is pushed out on both sides
// along the mitred normal, and carries its signed distance from the centre
// line, from which the fragment shader computes coverage. (GL_LINE_SMOOTH on
// llvmpipe fades every segment at both ends, so a densely sampled curve made
// of sub-pixel segments comes out pale; a strip has no inner ends.)
std::vector<float> line_strip(const std::vector<float>& xy, float width) {
    std::vector<float> p;  // the points, with near-duplicates dropped (no direction there)
    for (std::size_t k = 0; k + 1 < xy.size(); k += 2) {
        const std::size_t n = p.size();
        if (n >= 2 && std::hypot(xy[k] - p[n - 2], xy[k + 1] - p[n - 1]) < 0.05f) continue;
        p.push_back(xy[k]);
        p.push_back(xy[k + 1]);
    }
    const std::size_t n = p.size() / 2;
    std::vector<float> out;
    if (n < 2) return out;
    const float reach = 0.5f * width + 1.0f;   // the strip's half width: line plus the fading pixel
    auto unit_normal = [&](std::size_t a, std::size_t b) {
        const float dx = p[2 * b] - p[2 * a], dy = p[2 * b + 1] - p[2 * a + 1];
        const float len = std::hypot(dx, dy);
        return std::pair<float, float>{-dy / len, dx / len};
    };
    out.reserve(n * 6);
    for (std::size_t k = 0; k < n; ++k) {
        auto [nx, ny] = unit_normal(k == 0 ? 0 : k - 1, k == 0 ? 1 : k);
        float scale = 1.0f;
        if (k > 0 && k + 1 < n) {
            const auto [mx, my] = unit_normal(k, k + 1);
            const float sx = nx + mx, sy = ny + my, len = std::hypot(sx, sy);
            if (len > 1e-3f) {
                const float cx = sx / len, cy = sy / len;
                // The mitre grows as 1/cos of half the turn; capped at 3 so that
                // a near reversal does not spike.
                scale = std::min(3.0f, 1.0f / std::max(1e-3f, cx * mx + cy * my));
                nx = cx;
                ny = cy;
            }
        }
        const float x = p[2 * k], y = p[2 * k + 1];
        out.insert(out.end(), {x + nx * reach * scale, y + ny * reach * scale, reach,
                               x - nx * reach * scale, y - ny * reach * scale, -reach});
    }
    return out;
}

}  // namespace

void Canvas::fill_rect(Rect r, Rgba colour) {
    const float x0 = float(r.x0), y0 = float(r.y0), x1 = float(r.x1), y1 = float(r.y1);
    const std::vector<float> quad = {x0, y0, 0, x1, y0, 0, x0, y1, 0, x1, y1, 0};
    glDisable(GL_SCISSOR_TEST);
    draw(GL_TRIANGLE_STRIP, quad, colour, 1.0f, 0, 0.0f);
}

namespace {
void scissor(Rect clip, int image_height) {
    glEnable(GL_SCISSOR_TEST);
    // GL counts scissor rows from the bottom.
    glScissor(clip.x0, image_height - clip.y1, clip.x1 - clip.x0, clip.y1 - clip.y0);
}
}  // namespace

void Canvas::polyline(const std::vector<float>& xy, float width, Rgba colour, Rect clip) {
    scissor(clip, impl_->height);
    draw(GL_TRIANGLE_STRIP, line_strip(xy, width), colour, 1.0f, 0, 0.5f * width);
    glDisable(GL_SCISSOR_TEST);
}

void Canvas::markers(const std::vector<float>& xy, float size, Rgba colour, Rect clip, int shape) {
    scissor(clip, impl_->height);
    // One pixel of margin lets the anti-aliased rim fade out instead of being cut.
    draw(GL_POINTS, with_zero_across(xy), colour, size + 1.0f, shape, 0.0f);
    glDisable(GL_SCISSOR_TEST);
}

Image Canvas::finish() {
    const std::vector<unsigned char>& buffer = impl_->context->read();   // RGBA, rows bottom-up
    Image image(impl_->width, impl_->height);
    for (int y = 0; y < impl_->height; ++y) {
        const unsigned char* row = &buffer[std::size_t(impl_->height - 1 - y) * impl_->width * 4];
        for (int x = 0; x < impl_->width; ++x) {
            std::uint8_t* d = image.at(x, y);
            d[0] = row[4 * x];
            d[1] = row[4 * x + 1];
            d[2] = row[4 * x + 2];
        }
    }
    return image;
}

}  // namespace plot
