// Animated PNG (APNG): frames of one size in one file that browsers and code
// hosts play, and that any PNG reader shows as its first frame.
//
//   plot::Animation film;
//   for (...) film.add(plot::render(fig));
//   film.save("figures/lesson05_animation.png", 80, 1500);
//
// Debian's libpng has no APNG support, so the three chunks APNG adds are
// written here around libpng's own encoding: acTL (how many frames), then
// for each frame an fcTL (its rectangle and how long it shows) and its image
// data, IDAT for the first frame and fdAT (a sequence number before the same
// bytes) for the rest. Each frame after the first stores only the rectangle
// of pixels that differ from the frame before, and in it the pixels that did
// not change are transparent, so that it is drawn over the frame before
// (blend "over"): the axes and labels that stay put cost nothing. The pixels
// are RGBA, opaque or transparent. The file is deterministic, like
// write_png's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "plot/image.hpp"
#include "plot/png.hpp"

namespace plot {

class Animation {
public:
    // Every frame must have the first frame's width and height.
    void add(const Image& frame);
    int frames() const { return int(encoded_.size()); }
    // Writes the file (atomically): each frame shows frame_ms milliseconds,
    // the last last_ms, and the animation loops for ever.
    void save(const std::filesystem::path& path, int frame_ms, int last_ms, const PngText& text = {}) const;

private:
    struct Encoded {
        int x = 0, y = 0, width = 0, height = 0;   // the rectangle this frame replaces
        std::vector<std::uint8_t> data;          // its zlib stream (RGBA rows), as in IDAT
    };
    Image first_, last_;
    std::vector<Encoded> encoded_;
};

// Reads an APNG back, every frame composed on the canvas as a player shows
// it (8-bit RGBA frames, dispose none, blend source or over: what
// Animation writes). A plain PNG gives one frame. Throws naming the file.
std::vector<Image> read_apng(const std::filesystem::path& path, std::vector<int>* delays_ms = nullptr);

}  // namespace plot
