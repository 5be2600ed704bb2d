#include "io/csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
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

std::vector<Column> read_csv(const std::filesystem::path& path) {
    const std::string where = path.filename().string();   // no folder of this machine in a message
    std::ifstream in(path);
    if (!in) throw std::runtime_error(where + ": cannot be read");
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw std::runtime_error(where + ": no header row");
    std::vector<Column> columns;
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) columns.push_back({name, {}});
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        std::istringstream fields(line);
        std::size_t k = 0;
        for (std::string field; std::getline(fields, field, ','); ++k) {
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (k >= columns.size() || field.empty() || *end != '\0' || !std::isfinite(v))
                throw std::runtime_error(where + ": line " + std::to_string(number) + " is not " +
                                         std::to_string(columns.size()) + " finite numbers");
            columns[k].values.push_back(v);
        }
        if (k != columns.size())
            throw std::runtime_error(where + ": line " + std::to_string(number) + " is not " +
                                     std::to_string(columns.size()) + " finite numbers");
    }
    return columns;
}

}  // namespace sph
