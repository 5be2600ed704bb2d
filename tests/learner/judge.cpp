#include "judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::judge {

namespace {
double worst_margin = 0.0;   // of the check running now
}  // namespace

std::string show(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

void margin(double error_over_tolerance) {
    if (!(error_over_tolerance <= worst_margin)) worst_margin = error_over_tolerance;   // NaN counts as the worst
}

void expect_near(const std::string& name, double got, double want, double tolerance, Wrong w) {
    const double error = std::abs(got - want);
    margin(error / tolerance);
    if (error <= tolerance) return;
    if (w.expected.empty()) w.expected = name + " = " + show(want);
    if (w.got.empty()) w.got = name + " = " + show(got);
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
