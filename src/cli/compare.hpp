// `sph compare A.csv B.csv`: how far apart two runs are.
#pragma once

#include <string>

namespace sph_cli {

// Prints the distance of two CSVs of sph run --csv (compare.cpp defines it)
// and returns the exit status; throws BadInput where either is not such a
// CSV or they have no x in common.
int compare_command(const std::string& a_file, const std::string& b_file);

}  // namespace sph_cli
