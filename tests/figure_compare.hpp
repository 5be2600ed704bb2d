// A figure against the committed expected one, pixel by pixel (an
// animated PNG frame by frame, the worst frame counting): what the figure
// checks use (tests/figure_check.hpp) and what the learner's command shows
// (tests/learner/compare_figures.cpp). No test framework here.
//
// A pixel differs when any of its channels differs by more than a channel
// tolerance; a figure differs when more than a fraction of its pixels do.
//
// How strict depends on who drew the expected figure (its "Renderer" text:
// the back end, then GL_RENDERER and GL_VERSION):
//
//   the same rasteriser (the same GL_RENDERER and GL_VERSION, whichever back
//     end made the context: OSMesa and EGL on Mesa 22.3.6's llvmpipe differ
//     in a few pixels by a few levels): llvmpipe is deterministic, so what
//     differs is the data. Round-off does not move a marker by a visible
//     amount, but one whose centre sits exactly on a pixel edge can flip to
//     the next pixel, by more than 32 levels: a build for the x86-64
//     baseline (no FMA, SSE2 instead of AVX-512) differs from this one by
//     such flips only, in fewer pixels than the fraction below, while the M4
//     kernel made 1e-3 larger moves more than that fraction in every lesson.
//     So: 32 levels, and at most 0.05 % of the pixels (tests/perturbations.cmake
//     shows the checks failing; a failing check prints the fraction).
//   another renderer (another Mesa, softpipe, a GPU): its anti-aliased edges
//     differ, in many pixels, most of them by little. Mesa's softpipe against
//     llvmpipe, counted at 48 levels, differs in fewer than 0.2 % of the
//     pixels, so 48 levels and 0.2 %; a real change in a lesson is larger
//     than that, a small one may not be.
#pragma once

#include <filesystem>
#include <string>

namespace sph::test {

struct Tolerance {
    int channel;            // levels (of 255) a channel may differ before its pixel counts as differing
    double pixel_fraction;  // of pixels that may differ
};
constexpr Tolerance same_renderer{32, 0.0005};
constexpr Tolerance other_renderer{48, 0.002};

// Whether a figure's Renderer text ("OSMesa; ..." or "EGL, ...; ...") says
// it was drawn by `backend`, as the build names it: "osmesa" or "egl".
inline bool drawn_with(const std::string& renderer, const std::string& backend) {
    return renderer.rfind(backend == "egl" ? "EGL" : "OSMesa", 0) == 0;
}

struct FigureDifference {
    std::string name;
    double fraction;          // of pixels that differ
    Tolerance tolerance;      // the one that applies
    std::string renderers;    // who drew the expected figure and the new one
    std::string diff_path;    // written only when the check fails
    std::string drawn_by = "";   // the new figure's renderer ("OSMesa; ..." or "EGL, ...; ...")
};

// The new figure against the expected one; when more pixels differ than the
// tolerance allows, writes NEW.diff.png (NEW.frameK.diff.png for an
// animation's frame) beside the new figure: differing pixels red over a
// faded copy of the expected figure. Throws std::runtime_error naming a
// figure that is missing.
FigureDifference compare_figure_files(const std::filesystem::path& expected_path, const std::filesystem::path& new_path);

}  // namespace sph::test
