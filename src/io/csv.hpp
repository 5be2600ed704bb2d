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

}  // namespace sph
