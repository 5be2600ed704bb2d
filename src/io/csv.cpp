#include "io/csv.hpp"

#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace sph {

void write_csv(const std::filesystem::path& path, const std::vector<Column>& columns) {
    const std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
    for (const auto& c : columns)
        if (c.values.size() != rows)
            throw std::runtime_error(path.string() + ": column " + c.name + " has " +
                                     std::to_string(c.values.size()) + " values, expected " + std::to_string(rows));
    write_file_atomically(path, [&](std::ostream& out) {
        for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << columns[k].name;
        out << "\n";
        char buf[32];
        for (std::size_t r = 0; r < rows; ++r) {
            for (std::size_t k = 0; k < columns.size(); ++k) {
                std::snprintf(buf, sizeof buf, "%.9g", columns[k].values[r]);
                out << (k ? "," : "") << buf;
            }
            out << "\n";
        }
    });
}

}  // namespace sph
