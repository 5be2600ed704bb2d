// `sph compare` (compare.hpp).
#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bad_input.hpp"
#include "io/text.hpp"
#include "reference.hpp"

namespace fs = std::filesystem;

namespace sph_cli {

// sph compare A.csv B.csv: the L1 distance of two runs' densities, the mean
// of |rho_A(x) - rho_B(x)| over the x both cover (each linear between its
// particles; the midpoint rule on 20000 points, far finer than any run's
// spacing), as for the convergence of a scene with no exact solution.
int compare_command(const std::string& a_file, const std::string& b_file) {
    const Reference a = load_reference(a_file, "compare"), b = load_reference(b_file, "compare");
    const double lo = std::max(a.x.front(), b.x.front()), hi = std::min(a.x.back(), b.x.back());
    if (!(hi > lo)) throw BadInput("compare " + sph::printable(a_file) + " " + sph::printable(b_file) + ": no x in common");
    constexpr int points = 20000;
    double sum = 0.0;
    for (int k = 0; k < points; ++k) {
        const double x = lo + (hi - lo) * (k + 0.5) / points;
        sum += std::abs(rho_at(a, x) - rho_at(b, x));
    }
    // Within csv_limits' magnitudes no sum here can overflow; should one
    // all the same, no number that is not one is printed as the answer.
    if (!std::isfinite(sum / points))
        throw BadInput("compare " + sph::printable(a_file) + " " + sph::printable(b_file) + ": the distance is not finite");
    std::printf("sph compare: L1(rho) = %.4g between %s (%zu rows) and %s (%zu rows), over [%.4g, %.4g]\n",
                sum / points, sph::printable(fs::path(a_file).filename().string()).c_str(), a.x.size(),
                sph::printable(fs::path(b_file).filename().string()).c_str(), b.x.size(), lo, hi);
    return 0;
}

}  // namespace sph_cli
