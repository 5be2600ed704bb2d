#include "judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <exception>
#include <iostream>
#include <new>
#include <sstream>

#include "course/learn_channel.hpp"
#include "lessons/01_kernel/not_written.hpp"

namespace sph::judge {

namespace {
double worst_margin = 0.0;   // of the check running now
}  // namespace

std::string show(double value, int digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    return text;
}

int digits_to_tell(double a, double b) {
    int digits = 6;
    while (digits < 17 && a != b && show(a, digits) == show(b, digits)) ++digits;
    return digits;
}

unsigned seed() {
    static const unsigned value = [] {
        if (const char* s = std::getenv("SPH_JUDGE_SEED"); s && *s) return unsigned(std::strtoul(s, nullptr, 10));
        return unsigned(std::random_device{}());
    }();
    return value;
}

std::string seed_line() {
    return "points drawn at random, seed " + std::to_string(seed()) + " (SPH_JUDGE_SEED=" + std::to_string(seed()) +
           " repeats them)";
}

void margin(double error_over_tolerance) {
    if (!(error_over_tolerance <= worst_margin)) worst_margin = error_over_tolerance;   // NaN counts as the worst
}

void expect_near(const std::string& name, double got, double want, double tolerance, Wrong w) {
    const double error = std::abs(got - want);
    margin(error / tolerance);
    if (error <= tolerance) return;
    const int digits = digits_to_tell(got, want);
    if (w.expected.empty()) w.expected = name + " = " + show(want, digits);
    if (w.got.empty()) w.got = name + " = " + show(got, digits);
    fail(std::move(w));
}

int run(const std::string& lesson, const std::vector<Check>& checks, int argc, char** argv) {
    // Run by ./learn, each check's start and the verdict go to its channel
    // (src/course/learn_channel.hpp), the verdict's lines with them; by hand,
    // the verdict is printed.
    const auto& channel = course::LearnChannel::get();
    bool margins = false;
    for (int k = 1; k < argc; ++k) {
        if (std::strcmp(argv[k], "--margins") == 0) {
            margins = true;
        } else if (std::strcmp(argv[k], "--list") == 0) {
            for (const auto& c : checks) std::cout << c.name << "\n";
            return 0;
        } else {
            std::cerr << "usage: " << argv[0] << " [--margins | --list]\n";
            return 2;
        }
    }
    std::ostringstream said;   // the verdict, for the channel
    std::ostream& out = channel.open() ? static_cast<std::ostream&>(said) : std::cout;
    const std::string total = std::to_string(checks.size());
    int passed = 0;
    // The verdict's end: its lines, then the record ./learn takes it from.
    const auto end = [&](const char* what, int status) {
        if (channel.open()) {
            std::string line;
            for (std::istringstream lines(said.str()); std::getline(lines, line);) channel.record("say", line);
            channel.record("end", std::string(what) + " " + std::to_string(passed) + "/" + total);
        }
        return status;
    };
    for (std::size_t k = 0; k < checks.size(); ++k) {
        const Check& c = checks[k];
        channel.record("check", std::to_string(k + 1) + "/" + total + " " + c.name + (c.hang.empty() ? "" : "\t" + c.hang));
        worst_margin = 0.0;
        try {
            c.run();
        } catch (const Failed& f) {
            const Wrong& w = f.wrong;
            out << "lesson " << lesson << ": " << w.what << "\n";
            if (!w.inputs.empty()) out << "  for      " << w.inputs << "\n";
            if (!w.expected.empty()) out << "  expected " << w.expected << "\n";
            if (!w.got.empty()) out << "  yours    " << w.got << "\n";
            if (!w.hint.empty()) out << "  hint     " << w.hint << "\n";
            if (margins) out << "  (check \"" << c.name << "\": error " << show(worst_margin) << " of its tolerance)\n";
            out << "lesson " << lesson << ": " << passed << " of " << checks.size() << " checks pass\n";
            return end("fail", 1);
        } catch (const plain::NotWritten& e) {
            out << e.what() << "\n";
            out << "lesson " << lesson << ": " << passed << " of " << checks.size() << " checks pass\n";
            return end("not-written", 3);
        } catch (const std::bad_alloc&) {
            out << "lesson " << lesson << ": checking " << c.name << " stopped: your code asked for more memory than it may have\n";
            return end("memory", 4);
        } catch (const std::exception& e) {
            out << "lesson " << lesson << ": checking " << c.name << " stopped: " << e.what() << "\n";
            return end("stopped", 4);
        }
        if (margins) out << "  pass  " << show(worst_margin) << " of its tolerance: " << c.name << "\n";
        ++passed;
    }
    out << "lesson " << lesson << ": all " << checks.size() << " checks pass\n";
    return end("pass", 0);
}

}  // namespace sph::judge
