#include "judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <exception>
#include <iostream>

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
    int passed = 0;
    for (const auto& c : checks) {
        worst_margin = 0.0;
        try {
            c.run();
        } catch (const Failed& f) {
            const Wrong& w = f.wrong;
            std::cout << "lesson " << lesson << ": " << w.what << "\n";
            if (!w.inputs.empty()) std::cout << "  for      " << w.inputs << "\n";
            if (!w.expected.empty()) std::cout << "  expected " << w.expected << "\n";
            if (!w.got.empty()) std::cout << "  yours    " << w.got << "\n";
            if (!w.hint.empty()) std::cout << "  hint     " << w.hint << "\n";
            if (margins) std::cout << "  (check \"" << c.name << "\": error " << show(worst_margin) << " of its tolerance)\n";
            std::cout << "lesson " << lesson << ": " << passed << " of " << checks.size() << " checks pass\n";
            return 1;
        } catch (const plain::NotWritten& e) {
            std::cout << e.what() << "\n";
            std::cout << "lesson " << lesson << ": " << passed << " of " << checks.size() << " checks pass\n";
            return 3;
        } catch (const std::exception& e) {
            std::cout << "lesson " << lesson << ": checking " << c.name << " stopped: " << e.what() << "\n";
            return 4;
        }
        if (margins) std::cout << "  pass  " << show(worst_margin) << " of its tolerance: " << c.name << "\n";
        ++passed;
    }
    std::cout << "lesson " << lesson << ": all " << checks.size() << " checks pass\n";
    return 0;
}

}  // namespace sph::judge
