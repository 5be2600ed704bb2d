// Another run read back from its CSV, for `sph run --reference` to draw and
// `sph compare` to measure against: both read it the same way.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "scene/limits.hpp"

namespace sph_cli {

// A run to compare with, from a CSV that sph run --csv wrote (a converged
// high-N run, say): x and rho, and v, P, eps where it has them.
struct Reference {
    std::string label;
    std::vector<double> x;
    std::map<sph::Quantity, std::vector<double>> values;
};

// Reads `file`; throws BadInput, naming `flag` and the file, where it is not
// such a CSV (no x or rho column, fewer than two rows, x not increasing).
Reference load_reference(const std::string& file, const std::string& flag = "--reference");

// A reference thinned for drawing: a line of a million rows on a panel 700
// pixels wide costs the renderer a great deal of memory and shows no more
// than one of a few thousand. Past `most` rows, each of `bins` equal
// stretches of x keeps its first and last row and, for every quantity, its
// least and greatest, so that the line's envelope is drawn as it is; up to
// `most` rows (the course's reference has 6400) nothing changes.
Reference drawn(const Reference& r, std::size_t most = sph::reference_drawn_whole,
                std::size_t bins = sph::reference_drawn_stretches);

// The density of a run between its rows, linear in x.
double rho_at(const Reference& r, double x);

}  // namespace sph_cli
