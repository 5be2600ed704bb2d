// Lesson 01 (support): how a function not written yet fails.
//
// The learner's copy of a lesson's functions (lessons/NN_topic/yours/, made
// by ./learn from the lesson's own file) has, where each body was,
//
//   SPH_NOT_WRITTEN("lesson 01: W(r, h), eq. (10)");
//
// Calling it throws NotWritten, whose message names the function, its
// equation and the line to write it at; the lesson programs and the checks
// print that one line and stop. (A logic_error, so that nothing that
// catches a breakdown of the flow, a runtime_error, takes it for one.)
#pragma once

#include <stdexcept>
#include <string>

namespace sph::plain {

struct NotWritten : std::logic_error {
    using std::logic_error::logic_error;
};

// "lesson 01: W(r, h), eq. (10), is not written yet (lessons/01_kernel/yours/kernel.cpp:12)":
// the file from its lessons/ folder on, not the machine's whole path.
[[noreturn]] inline void not_written(const char* what, const char* file, int line) {
    std::string where = file;
    if (const auto at = where.rfind("lessons/"); at != std::string::npos) where = where.substr(at);
    throw NotWritten(std::string(what) + ", is not written yet (" + where + ":" + std::to_string(line) + ")");
}

}  // namespace sph::plain

#define SPH_NOT_WRITTEN(what) ::sph::plain::not_written(what, __FILE__, __LINE__)
