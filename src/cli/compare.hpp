// `sph compare A.csv B.csv`: how far apart two runs are, for the convergence
// of a scene that has no exact solution to measure against.
#pragma once

#include <string>

namespace sph_cli {

// Prints the L1 distance of the two CSVs' densities (sph run --csv) over
// the x both cover; returns the exit status. Throws BadInput where either
// is not such a CSV or they have no x in common.
int compare_command(const std::string& a_file, const std::string& b_file);

}  // namespace sph_cli
