// Lesson 01 (support), inside the plot layer: what the PNG writer
// (plot/png.cpp) and the animations (plot/apng.cpp) share of libpng.
#pragma once

#include <png.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "plot/png.hpp"

namespace plot::libpng {

// zlib's best: figures are written once and read many times.
constexpr int compression_level = 9;

// libpng's error callback: throws, naming what was being read or written
// (the error pointer is a std::string). Its warnings are dropped.
[[noreturn]] inline void on_error(png_structp png, png_const_charp message) {
    auto* where = static_cast<const std::string*>(png_get_error_ptr(png));
    throw std::runtime_error(*where + ": " + message);
}
inline void on_warning(png_structp, png_const_charp) {}

// A libpng write (or read) struct and its info struct, destroyed with it.
// `where` names the file in error messages and must outlive the object.
struct Writer {
    png_structp png = nullptr;
    png_infop info = nullptr;
    explicit Writer(const std::string& where)
        : png(png_create_write_struct(PNG_LIBPNG_VER_STRING, (void*)&where, on_error, on_warning)) {
        if (!png) throw std::runtime_error(where + ": libpng cannot start");
        info = png_create_info_struct(png);
    }
    ~Writer() { png_destroy_write_struct(&png, &info); }
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;
};
struct Reader {
    png_structp png = nullptr;
    png_infop info = nullptr;
    explicit Reader(const std::string& where)
        : png(png_create_read_struct(PNG_LIBPNG_VER_STRING, (void*)&where, on_error, on_warning)) {
        if (!png) throw std::runtime_error(where + ": libpng cannot start");
        info = png_create_info_struct(png);
    }
    ~Reader() { png_destroy_read_struct(&png, &info, nullptr); }
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;
};

// Writes a PNG file atomically (sph::write_file_atomically_c): body(png,
// info) writes its chunks through libpng, errors naming the file.
template <class Body>
void write_file(const std::filesystem::path& path, Body body) {
    const std::string where = path.string();
    sph::write_file_atomically_c(path, [&](std::FILE* f) {
        Writer writer(where);
        png_init_io(writer.png, f);
        body(writer.png, writer.info);
    });
}

// Stores text as uncompressed tEXt chunks, which png_write_info writes (the
// strings of text must live until then).
inline void set_text(png_structp png, png_infop info, const PngText& text) {
    std::vector<png_text> chunks;
    for (const auto& [key, value] : text) {
        png_text t{};
        t.compression = PNG_TEXT_COMPRESSION_NONE;
        t.key = const_cast<char*>(key.c_str());
        t.text = const_cast<char*>(value.c_str());
        t.text_length = value.size();
        chunks.push_back(t);
    }
    if (!chunks.empty()) png_set_text(png, info, chunks.data(), int(chunks.size()));   // libpng copies them
}

// The header of an 8-bit, non-interlaced image of width x height of the
// given colour type (PNG_COLOR_TYPE_RGB, ..._RGB_ALPHA), at compression_level,
// with text: IHDR and the chunks before the image data, written now.
inline void write_header(png_structp png, png_infop info, int width, int height, int colour_type,
                         const PngText& text = {}) {
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, colour_type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, compression_level);
    set_text(png, info, text);
    png_write_info(png, info);
}

}  // namespace plot::libpng
