// Lesson 01 (support): text for figures, rasterised by FreeType in DejaVu Sans.
// Text is drawn on the CPU into the finished image: glyph coverage is blended
// over the pixels, so labels look the same whatever the GL driver.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plot/image.hpp"

namespace plot {

struct Rgb { std::uint8_t r, g, b; };

// A line of text as a coverage bitmap (0 = empty, 255 = ink).
struct TextBitmap {
    int width = 0, height = 0;   // bitmap size in pixels
    int baseline = 0;            // rows from the top of the bitmap to the baseline
    std::vector<std::uint8_t> coverage;
};

class Font {
public:
    // Opens the DejaVu Sans face found at configure time. Throws naming the file.
    Font();
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    // UTF-8 text at a pixel size (the em height).
    TextBitmap render(const std::string& utf8, int pixel_size, bool bold = false);

private:
    struct Impl;
    Impl* impl_;
};

enum class Align { start, centre, end };

// Blends a bitmap into image with its anchor at (x, y): horizontally by ax,
// vertically by ay (start = top, centre = middle, end = bottom of the bitmap).
// rotated = true turns the text 90 degrees anticlockwise (for y-axis labels).
void draw_text(Image& image, const TextBitmap& text, int x, int y, Align ax, Align ay, Rgb colour,
               bool rotated = false);

}  // namespace plot
