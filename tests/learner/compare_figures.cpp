// The learner's figures against the committed expected ones, for ./learn:
//
//   compare_figures EXPECTED_DIR NEW_DIR
//
// compares every PNG in NEW_DIR with the one of the same name in
// EXPECTED_DIR (tests/figure_compare.hpp: the figure checks' rule), and for
// each prints one verdict line: the same figure (within what a correct
// version written otherwise or another renderer moves), or not the
// expected figure, with how much of it differs against how much may. For
// each it draws one image, NAME.compare.png beside the learner's figure:
// the expected figure, theirs and the difference (differing pixels red over
// a faded copy of the expected), each under its title, and prints its path. Their checks judge their functions; this says whether their figure
// is the lesson's. Exit status 0 when every figure is the expected one, 1
// when one is not, 2 for bad arguments.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "figure_compare.hpp"
#include "plot/image.hpp"
#include "plot/png.hpp"
#include "plot/text.hpp"

namespace {

namespace fs = std::filesystem;

// The images one beside the other, each under its title, on white: in a
// row, or in a column when they are wider than tall.
plot::Image side_by_side(const std::vector<std::pair<std::string, plot::Image>>& panels, plot::Font& font) {
    constexpr int gap = 16, title = 40;
    const bool column = panels.front().second.width > panels.front().second.height;
    int width = 0, height = 0;
    for (const auto& [name, image] : panels) {
        width = column ? std::max(width, image.width) : width + image.width + gap;
        height = column ? height + title + image.height + gap : std::max(height, title + image.height + gap);
    }
    plot::Image out(width + (column ? 2 * gap : gap), height + gap);
    int x = gap, y0 = gap;
    for (const auto& [name, image] : panels) {
        for (int y = 0; y < image.height; ++y)
            std::copy(image.at(0, y), image.at(0, y) + 3 * image.width, out.at(x, y0 + title + y));
        plot::draw_text(out, font.render(name, 22, true), x + image.width / 2, y0 + title / 2, plot::Align::centre,
                        plot::Align::centre, {0, 0, 0});
        if (column) y0 += title + image.height + gap;
        else x += image.width + gap;
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || !fs::is_directory(argv[1]) || !fs::is_directory(argv[2])) {
        std::fprintf(stderr, "usage: compare_figures EXPECTED_DIR NEW_DIR\n");
        return 2;
    }
    std::vector<fs::path> figures;
    for (const auto& entry : fs::directory_iterator(argv[2])) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".png" && name.find(".diff.") == std::string::npos &&
            name.find(".compare.") == std::string::npos)
            figures.push_back(entry.path());
    }
    std::sort(figures.begin(), figures.end());
    plot::Font font;
    int differing = 0;
    for (const auto& figure : figures) {
        const fs::path expected = fs::path(argv[1]) / figure.filename();
        if (!fs::exists(expected)) continue;
        try {
            const auto d = sph::test::compare_figure_files(expected, figure);
            const bool same = d.fraction <= d.tolerance.pixel_fraction;
            if (!same) ++differing;
            std::printf("  %s: %s: %.3g %% of its pixels differ by more than %d levels (a correct version differs by at most %.3g %%)\n",
                        figure.filename().c_str(), same ? "the expected figure" : "NOT the expected figure",
                        100.0 * d.fraction, d.tolerance.channel, 100.0 * d.tolerance.pixel_fraction);
            // (An animation's first frame stands for it here.)
            const plot::Image e = plot::read_png(expected), g = plot::read_png(figure);
            if (e.width != g.width || e.height != g.height) continue;
            plot::Image diff(g.width, g.height);
            for (int y = 0; y < g.height; ++y)
                for (int x = 0; x < g.width; ++x) {
                    const auto *a = e.at(x, y), *b = g.at(x, y);
                    auto* o = diff.at(x, y);
                    bool off = false;
                    for (int c = 0; c < 3; ++c) off = off || std::abs(int(a[c]) - int(b[c])) > d.tolerance.channel;
                    for (int c = 0; c < 3; ++c) o[c] = off ? (c == 0 ? 220 : 30) : std::uint8_t(255 - (255 - a[c]) / 4);
                }
            const fs::path out = figure.parent_path() / (figure.stem().string() + ".compare.png");
            plot::write_png(out, side_by_side({{"expected", e}, {"yours", g}, {"the difference (red)", diff}}, font));
            std::printf("    side by side: %s\n", out.c_str());
        } catch (const std::exception& e) {
            ++differing;
            std::printf("  %s: %s\n", figure.filename().c_str(), e.what());
        }
    }
    return differing ? 1 : 0;
}
