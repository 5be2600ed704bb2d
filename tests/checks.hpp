// The tests' own checks, each with its tolerance stated the way the quantity
// is compared.
//
// doctest's Approx(want).epsilon(e) passes when |got - want| < e (1 +
// max(|got|, |want|)): for values below 1 that is an absolute tolerance of
// about e, so Approx(0.00189).epsilon(2e-5) accepts an error of 1 %. These
// say which kind of tolerance they mean, and print both values in full when
// they fail.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace sph::test {

inline std::string compared(double got, double want, double difference, double allowed, const char* kind) {
    char s[200];
    std::snprintf(s, sizeof s, "got %.17g, want %.17g: %s difference %.3g, allowed %.3g", got, want, kind, difference,
                  allowed);
    return s;
}

}  // namespace sph::test

// |got - want| <= tol |want|, as a CHECK, or a REQUIRE that stops the test
// case at the first failure (for checks in a loop over particles).
#define SPH_RELATIVE_(assertion, got, want, tol)                                                                  \
    do {                                                                                                          \
        const double sph_got_ = (got), sph_want_ = (want), sph_tol_ = (tol);                                      \
        const double sph_rel_ = std::abs(sph_got_ - sph_want_) / std::abs(sph_want_);                             \
        INFO(#got " against " #want ": " << sph::test::compared(sph_got_, sph_want_, sph_rel_, sph_tol_, "relative")); \
        assertion(std::abs(sph_got_ - sph_want_) <= sph_tol_ * std::abs(sph_want_));                              \
    } while (false)
#define CHECK_RELATIVE(got, want, tol) SPH_RELATIVE_(CHECK, got, want, tol)
#define REQUIRE_RELATIVE(got, want, tol) SPH_RELATIVE_(REQUIRE, got, want, tol)

// |got - want| <= tol.
#define CHECK_ABSOLUTE(got, want, tol)                                                                            \
    do {                                                                                                          \
        const double sph_got_ = (got), sph_want_ = (want), sph_tol_ = (tol);                                      \
        const double sph_abs_ = std::abs(sph_got_ - sph_want_);                                                   \
        INFO(#got " against " #want ": " << sph::test::compared(sph_got_, sph_want_, sph_abs_, sph_tol_, "absolute")); \
        CHECK(sph_abs_ <= sph_tol_);                                                                              \
    } while (false)

namespace sph::test {

// Half a unit in the last of `figures` significant figures of `quoted`: how
// far a value may be from the number printed for it (1.23e-3 to three
// figures: 5e-6).
inline double half_unit(double quoted, int figures) {
    return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(quoted))) - (figures - 1));
}

}  // namespace sph::test

// A number as the book (or the notes, or a paper) quotes it: got rounds to
// `quoted` at `figures` significant figures, i.e. |got - quoted| <= half a
// unit of the last.
#define CHECK_QUOTED(got, quoted, figures) CHECK_ABSOLUTE(got, quoted, sph::test::half_unit(quoted, figures))
