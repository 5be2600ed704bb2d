// Checks a lesson's figures against the committed expected figures.
//
// The lesson runs into build/test-figures/<lesson>/, and each PNG there is
// compared pixel by pixel with figures/<name>. A pixel differs when any of its
// channels differs by more than channel_tolerance; the check fails when more
// than pixel_fraction of the pixels differ, and then writes
// <name>.diff.png beside the new figure (differing pixels red over a faded
// copy of the expected figure) and reports the fraction.
#pragma once

#include <string>
#include <vector>

namespace sph::test {

// Mesa's llvmpipe is deterministic for one Mesa and LLVM version: same input,
// same bytes. Another rasteriser moves anti-aliased edge pixels. Measured on
// the lesson 01-02 figures against Mesa's softpipe (a different rasteriser of
// the same Mesa, standing in for another version): with a channel tolerance
// of 48 levels at most 0.06 % of the pixels differ (0.86 % at tolerance 0).
// A real change is larger: h 5 % larger in lesson 01 moves 0.62 % of the
// interpolant figure's pixels. So: 48 levels, and at most 0.2 % of pixels.
constexpr int channel_tolerance = 48;
constexpr double pixel_fraction = 0.002;

struct FigureDifference {
    std::string name;
    double fraction;        // of pixels that differ
    std::string diff_path;  // written only when the check fails
};

// Runs the lesson executable with its figures directory set to a fresh
// folder under the build tree and returns the folder. Fails the test if the
// lesson exits with an error.
std::string run_lesson(const std::string& executable, const std::string& lesson);

FigureDifference compare_with_expected(const std::string& new_dir, const std::string& name);

// Runs the lesson and checks each of its figures against the expected one.
void check_lesson_figures(const std::string& executable, const std::string& lesson,
                          const std::vector<std::string>& names);

}  // namespace sph::test
