#include "plot/apng.hpp"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "plot/libpng_shared.hpp"

namespace plot {
namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}
void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
    out.push_back(std::uint8_t(v >> 8));
    out.push_back(std::uint8_t(v));
}
std::uint32_t get32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// A PNG's chunks: its type and its data.
struct Chunk {
    std::string type;
    std::vector<std::uint8_t> data;
};

constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::vector<Chunk> chunks_of(const std::vector<std::uint8_t>& bytes, const std::string& where) {
    if (bytes.size() < 8 || std::memcmp(bytes.data(), signature, 8) != 0)
        throw std::runtime_error(where + ": not a PNG file");
    std::vector<Chunk> chunks;
    std::size_t at = 8;
    while (at + 12 <= bytes.size()) {
        const std::uint32_t length = get32(&bytes[at]);
        if (length > bytes.size() - at - 12) throw std::runtime_error(where + ": a chunk runs past the end");
        Chunk c;
        c.type.assign(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
        c.data.assign(bytes.begin() + std::ptrdiff_t(at + 8), bytes.begin() + std::ptrdiff_t(at + 8 + length));
        const std::uint32_t crc = get32(&bytes[at + 8 + length]);
        std::uint32_t mine = std::uint32_t(crc32(0, &bytes[at + 4], 4 + length));
        if (crc != mine) throw std::runtime_error(where + ": chunk " + c.type + " fails its CRC");
        chunks.push_back(std::move(c));
        at += 12 + length;
        if (chunks.back().type == "IEND") return chunks;
    }
    throw std::runtime_error(where + ": no IEND chunk");
}

void append_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
    put32(out, std::uint32_t(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, std::uint32_t(crc32(0, &out[start], uInt(out.size() - start))));
}

// Writes the rows of the rectangle (x, y, w, h) of image as RGBA. Where
// `before` is given, a pixel equal to its pixel there is left transparent
// (0, 0, 0, 0), so that the frame draws only what changed (and the runs of
// zeros compress to almost nothing); the others are opaque.
void write_rgba_rows(png_structp png, const Image& image, const Image* before, int x, int y, int w, int h) {
    std::vector<std::uint8_t> rgba(std::size_t(w) * 4);
    for (int row = y; row < y + h; ++row) {
        for (int col = 0; col < w; ++col) {
            const std::uint8_t* c = image.at(x + col, row);
            std::uint8_t* o = &rgba[std::size_t(col) * 4];
            if (before && std::memcmp(c, before->at(x + col, row), 3) == 0) {
                o[0] = o[1] = o[2] = o[3] = 0;
            } else {
                o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 255;
            }
        }
        png_write_row(png, rgba.data());
    }
}

// The zlib stream libpng makes of the rectangle (x, y, w, h) of image as RGBA:
// the concatenated data of the IDAT chunks of a PNG of just that rectangle
// (pixels as write_rgba_rows leaves them).
std::vector<std::uint8_t> compressed_rows(const Image& image, const Image* before, int x, int y, int w, int h) {
    const std::string where = "APNG frame";
    std::vector<std::uint8_t> png_bytes;
    libpng::Writer writer(where);
    png_structp png = writer.png;
    png_infop info = writer.info;
    png_set_write_fn(
        png, &png_bytes,
        [](png_structp s, png_bytep data, size_t n) {
            auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(s));
            out->insert(out->end(), data, data + n);
        },
        [](png_structp) {});
    libpng::write_header(png, info, w, h, PNG_COLOR_TYPE_RGB_ALPHA);
    write_rgba_rows(png, image, before, x, y, w, h);
    png_write_end(png, nullptr);
    std::vector<std::uint8_t> data;
    for (const Chunk& c : chunks_of(png_bytes, where))
        if (c.type == "IDAT") data.insert(data.end(), c.data.begin(), c.data.end());
    return data;
}

std::vector<std::uint8_t> frame_control(std::uint32_t sequence, int w, int h, int x, int y, int delay_ms) {
    std::vector<std::uint8_t> d;
    put32(d, sequence);
    put32(d, std::uint32_t(w));
    put32(d, std::uint32_t(h));
    put32(d, std::uint32_t(x));
    put32(d, std::uint32_t(y));
    put16(d, std::uint16_t(delay_ms));   // the delay as delay_ms / 1000 s
    put16(d, 1000);
    d.push_back(0);   // dispose: none (the next frame draws over this one)
    d.push_back(1);   // blend: over (its transparent pixels keep what was there)
    return d;
}

// Decodes a one-frame RGBA PNG in memory: w * h * 4 bytes, rows top down.
std::vector<std::uint8_t> decode(const std::vector<std::uint8_t>& bytes, const std::string& where) {
    struct Source {
        const std::vector<std::uint8_t>* bytes;
        std::size_t at;
    } source{&bytes, 0};
    libpng::Reader reader(where);
    png_structp png = reader.png;
    png_infop info = reader.info;
    png_set_read_fn(png, &source, [](png_structp s, png_bytep data, size_t n) {
        auto* r = static_cast<Source*>(png_get_io_ptr(s));
        if (n > r->bytes->size() - r->at) png_error(s, "truncated frame");
        std::memcpy(data, r->bytes->data() + r->at, n);
        r->at += n;
    });
    png_read_info(png, info);
    if (png_get_bit_depth(png, info) != 8 || png_get_color_type(png, info) != PNG_COLOR_TYPE_RGB_ALPHA)
        throw std::runtime_error(where + ": not an 8-bit RGBA animation");
    const int w = int(png_get_image_width(png, info)), h = int(png_get_image_height(png, info));
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y) png_read_row(png, &rgba[std::size_t(y) * w * 4], nullptr);
    return rgba;
}

}  // namespace

void Animation::add(const Image& frame) {
    if (encoded_.empty()) {
        first_ = frame;
        last_ = frame;
        encoded_.push_back({0, 0, frame.width, frame.height, {}});   // written from first_ by save()
        return;
    }
    if (frame.width != first_.width || frame.height != first_.height)
        throw std::runtime_error("animation frame " + std::to_string(encoded_.size()) + " is " +
                                 std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", not " +
                                 std::to_string(first_.width) + "x" + std::to_string(first_.height));
    // The rectangle of pixels that changed (one pixel when none did: a frame
    // cannot be empty).
    int x0 = frame.width, y0 = frame.height, x1 = -1, y1 = -1;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if (std::memcmp(frame.at(x, y), last_.at(x, y), 3) != 0) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    if (x1 < 0) x0 = y0 = x1 = y1 = 0;
    const int w = x1 - x0 + 1, h = y1 - y0 + 1;
    encoded_.push_back({x0, y0, w, h, compressed_rows(frame, &last_, x0, y0, w, h)});
    last_ = frame;
}

void Animation::save(const std::filesystem::path& path, int frame_ms, int last_ms, const PngText& text) const {
    if (encoded_.empty()) throw std::runtime_error(path.string() + ": an animation with no frames");
    libpng::write_file(path, [&](png_structp png, png_infop info) {
        libpng::write_header(png, info, first_.width, first_.height, PNG_COLOR_TYPE_RGB_ALPHA, text);
        const int n = frames();
        auto delay = [&](int k) { return k == n - 1 ? last_ms : frame_ms; };
        std::vector<std::uint8_t> actl;
        put32(actl, std::uint32_t(n));
        put32(actl, 0);   // plays: 0, for ever
        png_write_chunk(png, reinterpret_cast<png_const_bytep>("acTL"), actl.data(), actl.size());
        std::uint32_t sequence = 0;
        const auto fctl0 = frame_control(sequence++, first_.width, first_.height, 0, 0, delay(0));
        png_write_chunk(png, reinterpret_cast<png_const_bytep>("fcTL"), fctl0.data(), fctl0.size());
        write_rgba_rows(png, first_, nullptr, 0, 0, first_.width, first_.height);
        for (int k = 1; k < n; ++k) {
            const Encoded& e = encoded_[std::size_t(k)];
            const auto fctl = frame_control(sequence++, e.width, e.height, e.x, e.y, delay(k));
            png_write_chunk(png, reinterpret_cast<png_const_bytep>("fcTL"), fctl.data(), fctl.size());
            std::vector<std::uint8_t> fdat;
            put32(fdat, sequence++);
            fdat.insert(fdat.end(), e.data.begin(), e.data.end());
            png_write_chunk(png, reinterpret_cast<png_const_bytep>("fdAT"), fdat.data(), fdat.size());
        }
        png_write_end(png, nullptr);
    });
}

std::vector<Image> read_apng(const std::filesystem::path& path, std::vector<int>* delays_ms) {
    const std::string where = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(where + ": cannot open");
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::vector<Chunk> chunks = chunks_of(bytes, where);
    if (chunks.empty() || chunks[0].type != "IHDR" || chunks[0].data.size() != 13)
        throw std::runtime_error(where + ": no IHDR first");
    const Chunk& ihdr = chunks[0];
    const int width = int(get32(&ihdr.data[0])), height = int(get32(&ihdr.data[4]));

    // A frame's own PNG: the IHDR with the frame's size, and its data as IDAT.
    auto frame_png = [&](int w, int h, const std::vector<std::uint8_t>& data) {
        std::vector<std::uint8_t> out(signature, signature + 8);
        std::vector<std::uint8_t> header = ihdr.data;
        header.erase(header.begin(), header.begin() + 8);
        std::vector<std::uint8_t> sized;
        put32(sized, std::uint32_t(w));
        put32(sized, std::uint32_t(h));
        sized.insert(sized.end(), header.begin(), header.end());
        append_chunk(out, "IHDR", sized);
        append_chunk(out, "IDAT", data);
        append_chunk(out, "IEND", {});
        return out;
    };

    struct Frame {
        int x = 0, y = 0, w = 0, h = 0, delay = 0, blend = 0;
        std::vector<std::uint8_t> data;
    };
    std::vector<Frame> frames;
    std::vector<std::uint8_t> idat;
    bool animated = false;
    for (const Chunk& c : chunks) {
        if (c.type == "acTL") animated = true;
        if (c.type == "fcTL") {
            if (c.data.size() != 26) throw std::runtime_error(where + ": an fcTL chunk of the wrong size");
            if (c.data[24] != 0)
                throw std::runtime_error(where + ": a frame disposed otherwise than this reader knows");
            Frame fr;
            fr.w = int(get32(&c.data[4]));
            fr.h = int(get32(&c.data[8]));
            fr.x = int(get32(&c.data[12]));
            fr.y = int(get32(&c.data[16]));
            const int num = c.data[20] << 8 | c.data[21], den = c.data[22] << 8 | c.data[23];
            fr.delay = 1000 * num / (den == 0 ? 100 : den);
            fr.blend = c.data[25];
            if (fr.w < 1 || fr.h < 1 || fr.x + fr.w > width || fr.y + fr.h > height)
                throw std::runtime_error(where + ": a frame outside the image");
            frames.push_back(std::move(fr));
        } else if (c.type == "IDAT") {
            idat.insert(idat.end(), c.data.begin(), c.data.end());
        } else if (c.type == "fdAT") {
            if (frames.empty() || c.data.size() < 4) throw std::runtime_error(where + ": fdAT before any fcTL");
            frames.back().data.insert(frames.back().data.end(), c.data.begin() + 4, c.data.end());
        }
    }
    std::vector<Image> images;
    if (!animated || frames.empty()) {
        images.push_back(read_png(path));
        if (delays_ms) *delays_ms = {0};
        return images;
    }
    frames[0].data = idat;
    Image canvas(width, height);
    if (delays_ms) delays_ms->clear();
    for (const Frame& fr : frames) {
        const std::vector<std::uint8_t> part = decode(frame_png(fr.w, fr.h, fr.data), where);
        // Source: the rectangle replaces the canvas; over: alpha-composited
        // onto it (this file's pixels are opaque or fully transparent).
        for (int y = 0; y < fr.h; ++y)
            for (int x = 0; x < fr.w; ++x) {
                const std::uint8_t* s = &part[(std::size_t(y) * fr.w + x) * 4];
                std::uint8_t* d = canvas.at(fr.x + x, fr.y + y);
                const int a = fr.blend == 0 ? 255 : s[3];
                for (int c = 0; c < 3; ++c) d[c] = std::uint8_t((s[c] * a + d[c] * (255 - a) + 127) / 255);
            }
        images.push_back(canvas);
        if (delays_ms) delays_ms->push_back(fr.delay);
    }
    return images;
}

}  // namespace plot
