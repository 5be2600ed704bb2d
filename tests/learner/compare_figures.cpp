// The learner's figures against the committed expected ones, for ./learn:
//
//   compare_figures EXPECTED_DIR NEW_DIR
//
// compares every PNG in NEW_DIR with the one of the same name in
// EXPECTED_DIR (tests/figure_compare.hpp: the figure checks' rule) and
// prints, for each, the two paths, how much of it differs and, where more
// than the tolerance does, the diff image it wrote. Information for the
// learner, not a verdict: their checks judge their functions, and a correct
// version written otherwise may move a marker by a pixel. Exit status 0, or
// 2 for bad arguments.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "figure_compare.hpp"

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    if (argc != 3 || !fs::is_directory(argv[1]) || !fs::is_directory(argv[2])) {
        std::fprintf(stderr, "usage: compare_figures EXPECTED_DIR NEW_DIR\n");
        return 2;
    }
    std::vector<fs::path> figures;
    for (const auto& entry : fs::directory_iterator(argv[2])) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".png" && name.find(".diff.") == std::string::npos) figures.push_back(entry.path());
    }
    std::sort(figures.begin(), figures.end());
    for (const auto& figure : figures) {
        const fs::path expected = fs::path(argv[1]) / figure.filename();
        if (!fs::exists(expected)) continue;
        try {
            const auto d = sph::test::compare_figure_files(expected, figure);
            std::printf("  %s\n    yours    %s\n    expected %s\n    %.3g %% of its pixels differ by more than %d levels%s%s\n",
                        figure.filename().c_str(), figure.c_str(), expected.c_str(), 100.0 * d.fraction, d.tolerance.channel,
                        d.diff_path.empty() ? " (the same figure, but for what round-off moves)" : "; the difference: ",
                        d.diff_path.c_str());
        } catch (const std::exception& e) {
            std::printf("  %s: %s\n", figure.filename().c_str(), e.what());
        }
    }
    return 0;
}
