#include "plot/png.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "plot/libpng_shared.hpp"

namespace plot {

void write_png(const std::filesystem::path& path, const Image& image, const PngText& text) {
    libpng::write_file(path, [&](png_structp png, png_infop info) {
        libpng::write_header(png, info, image.width, image.height, PNG_COLOR_TYPE_RGB, text);
        for (int y = 0; y < image.height; ++y)
            png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
        png_write_end(png, nullptr);
    });
}

Image read_png(const std::filesystem::path& path, PngText* text) {
    const std::string where = path.string();
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw std::runtime_error(where + ": cannot open");
    libpng::Reader r(where);
    png_structp png = r.png;
    png_infop info = r.info;
    png_init_io(png, f.get());
    png_read_info(png, info);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_palette_to_rgb(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    Image image(int(png_get_image_width(png, info)), int(png_get_image_height(png, info)));
    if (png_get_rowbytes(png, info) != std::size_t(image.width) * 3)
        throw std::runtime_error(where + ": not an 8-bit RGB image");
    for (int y = 0; y < image.height; ++y) png_read_row(png, image.at(0, y), nullptr);
    png_read_end(png, info);
    if (text) {
        png_textp chunks = nullptr;
        int n = png_get_text(png, info, &chunks, nullptr);
        for (int k = 0; k < n; ++k) (*text)[chunks[k].key] = chunks[k].text;
    }
    return image;
}

}  // namespace plot
