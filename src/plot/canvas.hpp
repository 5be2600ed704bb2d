// Lesson 01 (support): the off-screen GL canvas that every figure is drawn on.
// One context (OpenGL 3.3 core profile, llvmpipe on the CPU; OSMesa or EGL,
// gl_context.hpp) per process, made on first use and reused for every figure. Coordinates are in
// pixels, origin at the top left, y down, as in the finished image.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plot/image.hpp"

namespace plot {

struct Rgba { float r, g, b, a = 1.0f; };

// A pixel rectangle [x0, x1) x [y0, y1).
struct Rect { int x0, y0, x1, y1; };

class Canvas {
public:
    // The process's canvas. Throws std::runtime_error, with what to try, when
    // no context can be made.
    static Canvas& get();

    // A canvas asking for OpenGL major.minor core profile; for tests of the
    // error path. Throws as get() does.
    static std::unique_ptr<Canvas> create(int major, int minor);

    // Which renderer draws: the back end, GL_RENDERER and GL_VERSION, e.g.
    // "OSMesa; llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6".
    // Saved with every figure, so that a comparison knows whether two figures
    // came from the same rasteriser.
    const std::string& renderer() const;

    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    void begin(int width, int height, Rgba background);
    void fill_rect(Rect r, Rgba colour);
    // A polyline through points (x0, y0, x1, y1, ...), anti-aliased, clipped to clip.
    void polyline(const std::vector<float>& xy, float width, Rgba colour, Rect clip);
    // Markers of diameter size centred on the points, clipped to clip: shape 1
    // a disc, 2 a square, 3 a diamond, 4 and 5 a triangle up and down.
    void markers(const std::vector<float>& xy, float size, Rgba colour, Rect clip, int shape = 1);
    Image finish();

private:
    Canvas(int major, int minor);
    void draw(unsigned mode, const std::vector<float>& xya, Rgba colour, float size, int shape, float half_width);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace plot
