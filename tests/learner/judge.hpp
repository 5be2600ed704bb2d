// The learner's checks (label learner): what every correct version of a
// lesson's functions satisfies, and messages written for the learner.
//
// A lesson's checks are a list of Checks run in order; the first that fails
// stops the run, and what it prints is one line that says what is wrong,
// then the inputs, what was expected, what the learner's code gave, and one
// hint:
//
//   lesson 01: W(r, h) is negative at q = 1.5: eq. (10)'s second branch is (2 - q)^3 / 4
//     for      r = 1.5, h = 1 (q = 1.5)
//     expected W = 0.0208333  (2/(3h) (2 - q)^3 / 4)
//     yours    W = -0.229167
//     hint     the worksheet prints (2 - q^3): a misprint (lesson 01's text says why)
//
// A function not written yet stops the run with its own line ("lesson 01:
// W(r, h), eq. (10), is not written yet (lessons/01_kernel/yours/
// kernel.cpp:23)"). Exit status: 0 every check passes, 1 one fails, 3 a
// function is not written yet, 4 something else went wrong (its message).
// Run by ./learn, the verdict goes to ./learn's channel instead, after a
// record of each check as it starts (src/course/learn_channel.hpp): what
// ./learn believes is that record, not the exit status alone.
//
// These are not the project's checks (tests/test_NN_*.cpp, which also pin
// this implementation's numbers and pixels): every tolerance here is one
// that any correct implementation of the worksheet's equations meets, and
// each is stated where it is used, with why it is that number.
// `--margins` prints, for each check, how close the learner's code came to
// its tolerance (the mistake catalogue records them: tests/learner/catalogue.cmake).
#pragma once

#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace sph::judge {

// What a check found, in the learner's words.
struct Wrong {
    std::string what;       // one sentence: "W(r, h) is negative at q = 1.5: ..."
    std::string inputs;     // "r = 1.5, h = 1 (q = 1.5)"
    std::string expected;   // "W = 0.0208333  (2/(3h) (2 - q)^3 / 4)"
    std::string got;        // "W = -0.229167"
    std::string hint;       // one sentence
};

// Thrown by a check that fails.
struct Failed {
    Wrong wrong;
};

[[noreturn]] inline void fail(Wrong w) { throw Failed{std::move(w)}; }

// A number written short, as the messages show it: 6 significant figures,
// or `digits`.
std::string show(double value, int digits = 6);
// How many significant figures tell a from b apart when they differ (at
// least 6, at most 17): a right value must not look wrong beside the
// expected one, nor a wrong one look right.
int digits_to_tell(double a, double b);

// The seed of the checks that sample at random (a new one each run, so
// that no learner's code can be fitted to the points), or the one in the
// environment's SPH_JUDGE_SEED; its line in a message says how to repeat it.
unsigned seed();
std::string seed_line();

// Records how close a check came: |error| / tolerance (below 1 passes).
void margin(double error_over_tolerance);

// |got - want| <= tolerance, else fail(w) with w.expected / w.got filled in
// as "name = value" when empty. The margin is recorded either way.
void expect_near(const std::string& name, double got, double want, double tolerance, Wrong w);

struct Check {
    std::string name;   // what it shows, for --margins and --list
    std::function<void()> run;
    std::string hang;   // what to suspect if it never returns (./learn says it), or empty
};

// Runs the checks of lesson `lesson` ("01") in order; see the top of this
// file for what it prints and returns. Arguments: --margins, --list.
int run(const std::string& lesson, const std::vector<Check>& checks, int argc, char** argv);

}  // namespace sph::judge
