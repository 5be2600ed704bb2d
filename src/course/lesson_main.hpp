// Lesson 01 (support): what every lesson's main does around its physics.
//
//   build/bin/lessonNN_topic [FIGURES_DIR]
//
// writes the lesson's figures into FIGURES_DIR (default: build/figures/, in
// the build tree, so that the exercises' runs never touch the committed
// expected figures in figures/, which only `bash .ci/setup figures`
// rewrites). An error becomes one line on stderr naming the program and a
// non-zero exit status, never a crash.
#pragma once

#include <filesystem>
#include <functional>

namespace sph {

int run_lesson(int argc, char** argv, const std::function<void(const std::filesystem::path& figures)>& body);

}  // namespace sph
