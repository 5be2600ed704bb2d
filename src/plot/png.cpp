#include "plot/png.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"

namespace plot {
namespace {

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
    auto* where = static_cast<const std::string*>(png_get_error_ptr(png));
    throw std::runtime_error(*where + ": " + message);
}

void on_png_warning(png_structp, png_const_charp) {}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, const PngText& text) {
    const std::string where = path.string();
    sph::write_file_atomically_c(path, [&](std::FILE* f) {
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, (void*)&where,
                                                  on_png_error, on_png_warning);
        if (!png) throw std::runtime_error(where + ": libpng cannot start");
        png_infop info = png_create_info_struct(png);
        struct Guard {
            png_structp& p; png_infop& i;
            ~Guard() { png_destroy_write_struct(&p, &i); }
        } guard{png, info};
        png_init_io(png, f);
        png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_set_compression_level(png, 9);
        std::vector<png_text> chunks;
        for (const auto& [key, value] : text) {
            png_text t{};
            t.compression = PNG_TEXT_COMPRESSION_NONE;
            t.key = const_cast<char*>(key.c_str());
            t.text = const_cast<char*>(value.c_str());
            t.text_length = value.size();
            chunks.push_back(t);
        }
        if (!chunks.empty()) png_set_text(png, info, chunks.data(), int(chunks.size()));
        png_write_info(png, info);
        for (int y = 0; y < image.height; ++y)
            png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
        png_write_end(png, nullptr);
    });
}

Image read_png(const std::filesystem::path& path, PngText* text) {
    const std::string where = path.string();
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw std::runtime_error(where + ": cannot open");
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, (void*)&where,
                                             on_png_error, on_png_warning);
    png_infop info = png_create_info_struct(png);
    struct Guard {
        png_structp& p; png_infop& i;
        ~Guard() { png_destroy_read_struct(&p, &i, nullptr); }
    } guard{png, info};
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
