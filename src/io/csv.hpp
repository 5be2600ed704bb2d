// Lesson 02 (support): the data behind a figure, as CSV beside its PNG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/input_file.hpp"

namespace sph {

struct Column {
    std::string name;
    std::vector<double> values;
};

// Header row first, one row per value, %.9g; written atomically. All columns
// must have the same length (throws otherwise, naming the file).
void write_csv(const std::filesystem::path& path, const std::vector<Column>& columns);

// What read_csv takes at most. The reader keeps only the numbers (8 bytes
// each), so memory stays below max_lines x max_columns x 8 bytes however
// the file is made.
struct CsvLimits {
    InputLimits file;              // bytes, lines (the header's included), bytes a line
    std::size_t max_columns;
    double max_magnitude;          // |value| at most this: sums and differences of values stay finite
};

// Reads a CSV of numbers with a header row (what write_csv writes): one
// column per header name, every row as many finite numbers as there are
// names, each within max_magnitude; blank lines are skipped and a "\r\n"
// line break is one. Throws std::runtime_error naming the file (its name,
// no folder), and the line where one is wrong.
std::vector<Column> read_csv(const std::filesystem::path& path, const CsvLimits& limits);

}  // namespace sph
