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
// (The comparison and its tolerances: tests/figure_compare.hpp.)
#pragma once

#include <string>
#include <vector>

#include "figure_compare.hpp"

namespace sph::test {

// The lesson program this suite checks (the real one, or for the suites of
// tests/perturbations.cmake a perturbed copy), the lesson's name
// ("lesson05") and the figures its manifest names (lessons/NN_topic/
// lesson.toml, separated by ';'). Each lesson suite gets them from a file of
// its own that the build writes (sph_lesson_test in tests/CMakeLists.txt),
// not from the suite's compile flags: a perturbed suite then links the same
// object file as the real one wherever the change does not reach what the
// suite compiles.
extern const char* const lesson_executable;
extern const char* const lesson_name;
extern const char* const lesson_figures;

// Runs the lesson executable with its figures directory set to a fresh
// folder under the build tree and returns the folder. Fails the test if the
// lesson exits with an error.
std::string run_lesson(const std::string& executable, const std::string& lesson);

// Runs the lesson and checks each figure its manifest names against the
// expected one, and that it draws no other. The environment's
// SPH_LESSON_UNDER_TEST, if set, names another build of the lesson's program
// to run in its place (tests/perturbations.cmake: the lesson linked with one
// of its functions made wrong).
void check_lesson_figures();

}  // namespace sph::test
