// Checks a lesson's figures against the committed expected figures.
//
// The lesson runs into build/test-figures/<lesson>/<program>/, and each PNG there is
// compared pixel by pixel with figures/<name> (an animated PNG frame by frame,
// the worst frame counting). A pixel differs when any of its
// channels differs by more than a channel tolerance; the check fails when more
// than a fraction of the pixels differ, and then writes <name>.diff.png beside
// the new figure (differing pixels red over a faded copy of the expected
// figure) and reports the fraction and the renderers that drew both.
//
// How strict depends on who drew the expected figure (its "Renderer" text:
// the back end, then GL_RENDERER and GL_VERSION):
//
//   the same rasteriser (the same GL_RENDERER and GL_VERSION, whichever back
//     end made the context: OSMesa and EGL on Mesa 22.3.6's llvmpipe differ
//     in under 0.01 % of a figure's pixels, by at most 4 levels): llvmpipe
//     is deterministic, so what differs is the
//     data. Round-off does not move a marker by a visible amount, but one
//     whose centre sits exactly on a pixel edge can flip to the next pixel:
//     measured against a build for the x86-64 baseline (no FMA, SSE2 instead
//     of AVX-512), 14 of the 15 figures were identical and lesson02_boundaries
//     differed in 0.034 % of its pixels by more than 32 levels. The M4 kernel
//     made 1e-3 larger moves 0.047 % to 0.82 % of them in every lesson. So:
//     32 levels, and at most 0.05 % of the pixels (tests/perturbations.cmake
//     shows the checks failing).
//   another renderer (another Mesa, softpipe, a GPU): its anti-aliased edges
//     differ. Measured with Mesa's softpipe against llvmpipe: with a channel
//     tolerance of 48 levels at most 0.12 % of the pixels differ (0.86 % at
//     tolerance 0), so 48 levels and 0.2 %; a real change in a lesson is
//     larger than that, a small one may not be.
#pragma once

#include <string>
#include <vector>

namespace sph::test {

struct Tolerance {
    int channel;            // levels (of 255) a channel may differ before its pixel counts as differing
    double pixel_fraction;  // of pixels that may differ
};
constexpr Tolerance same_renderer{32, 0.0005};
constexpr Tolerance other_renderer{48, 0.002};

struct FigureDifference {
    std::string name;
    double fraction;          // of pixels that differ
    Tolerance tolerance;      // the one that applies
    std::string renderers;    // who drew the expected figure and the new one
    std::string diff_path;    // written only when the check fails
};

// Runs the lesson executable with its figures directory set to a fresh
// folder under the build tree and returns the folder. Fails the test if the
// lesson exits with an error.
std::string run_lesson(const std::string& executable, const std::string& lesson);

FigureDifference compare_with_expected(const std::string& new_dir, const std::string& name);

// Runs the lesson and checks each of its figures against the expected one.
// The environment's SPH_LESSON_UNDER_TEST, if set, names another build of the
// lesson's program to run in its place (tests/perturbations.cmake: the
// lesson linked with one of its functions made wrong).
void check_lesson_figures(const std::string& executable, const std::string& lesson,
                          const std::vector<std::string>& names);

}  // namespace sph::test
