#include "figure_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "plot/apng.hpp"
#include "plot/png.hpp"

namespace sph::test {

FigureDifference compare_figure_files(const std::filesystem::path& expected_path, const std::filesystem::path& new_path) {
    for (const auto& path : {expected_path, new_path})
        if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("no figure " + path.string());
    const std::string name = new_path.filename().string();
    plot::PngText expected_text, got_text;
    plot::read_png(expected_path, &expected_text);   // for its text: who drew it
    plot::read_png(new_path, &got_text);
    const std::string drew_expected = expected_text["Renderer"], drew_got = got_text["Renderer"];
    // The rasteriser is GL_RENDERER and GL_VERSION, after the back end that
    // made the context ("OSMesa; ..." or "EGL, ...; ..."): OSMesa and EGL on
    // the same llvmpipe draw the same pixels but for a few at line edges.
    const auto rasteriser = [](const std::string& r) { return r.substr(std::min(r.size(), r.find("; "))); };
    const bool same = !drew_expected.empty() && rasteriser(drew_expected) == rasteriser(drew_got);
    FigureDifference d{name, 1.0, same ? same_renderer : other_renderer,
                       same ? "both drawn by " + drew_got
                            : "expected drawn by " + (drew_expected.empty() ? std::string("(not recorded)") : drew_expected) +
                                  ", new by " + drew_got,
                       "", drew_got};
    // Every frame of an animated PNG (a plain PNG is one frame); the worst
    // frame is the figure's difference.
    const std::vector<plot::Image> expected_frames = plot::read_apng(expected_path);
    const std::vector<plot::Image> got_frames = plot::read_apng(new_path);
    if (expected_frames.size() != got_frames.size()) return d;
    d.fraction = 0.0;
    for (std::size_t f = 0; f < got_frames.size(); ++f) {
        const plot::Image& e = expected_frames[f];
        const plot::Image& g = got_frames[f];
        if (e.width != g.width || e.height != g.height) return d.fraction = 1.0, d;
        plot::Image diff(g.width, g.height);
        std::size_t differing = 0;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                const auto* a = e.at(x, y);
                const auto* b = g.at(x, y);
                int worst = 0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
                auto* o = diff.at(x, y);
                if (worst > d.tolerance.channel) {
                    ++differing;
                    o[0] = 255; o[1] = 0; o[2] = 0;
                } else {
                    for (int c = 0; c < 3; ++c) o[c] = std::uint8_t(255 - (255 - a[c]) / 4);
                }
            }
        const double fraction = double(differing) / (double(g.width) * g.height);
        if (fraction <= d.fraction) continue;
        d.fraction = fraction;
        if (d.fraction > d.tolerance.pixel_fraction) {
            const std::string frame = got_frames.size() > 1 ? ".frame" + std::to_string(f) : "";
            d.diff_path = (new_path.parent_path() / (name + frame + ".diff.png")).string();
            plot::write_png(d.diff_path, diff);
        }
    }
    return d;
}

}  // namespace sph::test
