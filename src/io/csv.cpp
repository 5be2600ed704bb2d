#include "io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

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

namespace {

// The fields of a line, split at commas, each without the spaces around it.
std::vector<std::string_view> fields_of(std::string_view line) {
    std::vector<std::string_view> fields;
    for (std::size_t at = 0;;) {
        const std::size_t comma = line.find(',', at);
        std::string_view f = line.substr(at, comma == std::string_view::npos ? std::string_view::npos : comma - at);
        while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
        while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
        fields.push_back(f);
        if (comma == std::string_view::npos) return fields;
        at = comma + 1;
    }
}

}  // namespace

std::vector<Column> read_csv(const std::filesystem::path& path, const CsvLimits& limits) {
    const std::string where = printable(path.filename().string());   // no folder of this machine in a message
    std::vector<Column> columns;
    read_lines(path, where, {"CSV file"}, limits.file, [&](std::string_view line, std::size_t number) {
        const auto at_line = [&](const std::string& what) {
            return std::runtime_error(where + ": line " + std::to_string(number) + " " + what);
        };
        if (number == 1) {
            if (line.empty()) throw std::runtime_error(where + ": no header row");
            const auto names = fields_of(line);
            if (names.size() > limits.max_columns)
                throw at_line("has " + std::to_string(names.size()) + " columns, more than the " +
                              std::to_string(limits.max_columns) + " a CSV may have");
            for (const auto& name : names) columns.push_back({std::string(name), {}});
            return;
        }
        if (line.empty()) return;
        const auto fields = fields_of(line);
        const std::string expected =
            "is not " + std::to_string(columns.size()) + (columns.size() == 1 ? " finite number" : " finite numbers");
        if (fields.size() != columns.size()) throw at_line(expected);
        for (std::size_t k = 0; k < fields.size(); ++k) {
            double v = 0.0;
            const auto [end, error] = std::from_chars(fields[k].data(), fields[k].data() + fields[k].size(), v);
            if (fields[k].empty() || error != std::errc() || end != fields[k].data() + fields[k].size() ||
                !std::isfinite(v))
                throw at_line(expected);
            if (!(std::abs(v) <= limits.max_magnitude))
                throw at_line("holds " + shortest(v) + " (column " + printable(columns[k].name) +
                              "), beyond the " + shortest(limits.max_magnitude) + " a value may reach");
            columns[k].values.push_back(v);
        }
    });
    if (columns.empty()) throw std::runtime_error(where + ": no header row");
    return columns;
}

}  // namespace sph
