// Lesson 01 (support), inside the plot layer: what the PNG writer
// (plot/png.cpp) and the animations (plot/apng.cpp) share of libpng.
#pragma once

#include <png.h>

#include <stdexcept>
#include <string>
#include <vector>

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

}  // namespace plot::libpng
