#include "plot/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>

#ifndef SPH_FONT_REGULAR
#error "SPH_FONT_REGULAR must name DejaVuSans.ttf (set by CMake)"
#endif

namespace plot {

struct Font::Impl {
    FT_Library library = nullptr;
    FT_Face regular = nullptr;
    FT_Face bold = nullptr;
};

namespace {

FT_Face open_face(FT_Library library, const char* path) {
    FT_Face face = nullptr;
    if (FT_New_Face(library, path, 0, &face) != 0)
        throw std::runtime_error(std::string(path) + ": cannot load font (install fonts-dejavu-core)");
    return face;
}

// Decodes UTF-8 into code points; malformed bytes become U+FFFD.
std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = s[i];
        int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
        if (extra < 0 || i + extra >= s.size()) {   // not a lead byte, or cut short
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        char32_t cp = extra == 0 ? c : (c & (0x3F >> extra));
        for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        out.push_back(cp);
        i += extra + 1;
    }
    return out;
}

}  // namespace

Font::Font() : impl_(new Impl) {
    if (FT_Init_FreeType(&impl_->library) != 0) {
        delete impl_;
        throw std::runtime_error("FreeType cannot start");
    }
    try {
        impl_->regular = open_face(impl_->library, SPH_FONT_REGULAR);
        impl_->bold = open_face(impl_->library, SPH_FONT_BOLD);
    } catch (...) {
        FT_Done_FreeType(impl_->library);
        delete impl_;
        throw;
    }
}

Font::~Font() {
    FT_Done_Face(impl_->regular);
    FT_Done_Face(impl_->bold);
    FT_Done_FreeType(impl_->library);
    delete impl_;
}

TextBitmap Font::render(const std::string& utf8, int pixel_size, bool bold) {
    FT_Face face = bold ? impl_->bold : impl_->regular;
    FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixel_size));
    const auto text = decode_utf8(utf8);
    const int ascender = int(face->size->metrics.ascender >> 6);
    const int descender = int(-(face->size->metrics.descender >> 6));

    // Two passes: measure the advance, then draw each glyph at its pen position.
    struct Placed { int x; char32_t cp; };
    std::vector<Placed> placed;
    int pen = 0;
    FT_UInt previous = 0;
    for (char32_t cp : text) {
        FT_UInt index = FT_Get_Char_Index(face, cp);
        if (previous && index && FT_HAS_KERNING(face)) {
            FT_Vector k;
            FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &k);
            pen += int(k.x >> 6);
        }
        if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT) != 0) continue;
        placed.push_back({pen, cp});
        pen += int((face->glyph->advance.x + 32) >> 6);
        previous = index;
    }

    TextBitmap out;
    out.width = std::max(pen, 1) + 2;
    out.height = ascender + descender;
    out.baseline = ascender;
    out.coverage.assign(std::size_t(out.width) * out.height, 0);
    for (const auto& p : placed) {
        FT_UInt index = FT_Get_Char_Index(face, p.cp);
        if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) continue;
        const FT_GlyphSlot g = face->glyph;
        const FT_Bitmap& b = g->bitmap;
        for (unsigned row = 0; row < b.rows; ++row) {
            const int y = out.baseline - g->bitmap_top + int(row);
            if (y < 0 || y >= out.height) continue;
            for (unsigned col = 0; col < b.width; ++col) {
                const int x = p.x + g->bitmap_left + int(col) + 1;
                if (x < 0 || x >= out.width) continue;
                auto& dst = out.coverage[std::size_t(y) * out.width + x];
                dst = std::max<std::uint8_t>(dst, b.buffer[row * b.pitch + col]);
            }
        }
    }
    return out;
}

void draw_text(Image& image, const TextBitmap& text, int x, int y, Align ax, Align ay, Rgb colour,
               bool rotated) {
    // Size of the text as it lands on the image.
    const int w = rotated ? text.height : text.width;
    const int h = rotated ? text.width : text.height;
    auto offset = [](Align a, int size) { return a == Align::start ? 0 : a == Align::centre ? size / 2 : size; };
    const int x0 = x - offset(ax, w);
    const int y0 = y - offset(ay, h);
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            // Anticlockwise turn: image column i reads bitmap row i, image row j
            // reads bitmap column (width - 1 - j).
            const int sx = rotated ? text.width - 1 - j : i;
            const int sy = rotated ? i : j;
            const unsigned a = text.coverage[std::size_t(sy) * text.width + sx];
            const int px = x0 + i, py = y0 + j;
            if (a == 0 || px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
            std::uint8_t* d = image.at(px, py);
            const std::uint8_t c[3] = {colour.r, colour.g, colour.b};
            for (int k = 0; k < 3; ++k) d[k] = std::uint8_t((d[k] * (255 - a) + c[k] * a + 127) / 255);
        }
    }
}

}  // namespace plot
