// Lesson 02 (support): the data behind a figure, as CSV beside its PNG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct Column {
    std::string name;
    std::vector<double> values;
};

// Header row first, one row per value, %.9g; written atomically. All columns
// must have the same length (throws otherwise, naming the file).
void write_csv(const std::filesystem::path& path, const std::vector<Column>& columns);

// Reads a CSV of numbers with a header row (what write_csv writes): one
// column per header name, every row as many finite numbers as there are
// names. Throws std::runtime_error naming the file, and the line where one is
// wrong.
std::vector<Column> read_csv(const std::filesystem::path& path);

}  // namespace sph
