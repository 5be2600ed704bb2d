// Lesson 01 (support): PNG files through libpng.
// Writing is atomic (temporary file, then rename) and deterministic: no time
// stamp is stored, so the same image and text give the same bytes.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "plot/image.hpp"

namespace plot {

// Text chunks (tEXt) to store with the image, e.g. {"Parameters", "N=400 h/dx=2"}.
using PngText = std::map<std::string, std::string>;

void write_png(const std::filesystem::path& path, const Image& image, const PngText& text = {});

// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws naming the file.
Image read_png(const std::filesystem::path& path, PngText* text = nullptr);

}  // namespace plot
