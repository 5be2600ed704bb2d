#include "scene/limits.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace sph {

const KeyRange& range_of(const std::string& key, const std::string& note) {
    for (const auto& r : key_ranges)
        if (r.key == key && (note.empty() || r.note == note)) return r;
    throw std::logic_error("no range for the key " + key + (note.empty() ? "" : " (" + note + ")"));
}

std::string range_text(const KeyRange& r) {
    const auto number = [&](double v) { return r.integer ? std::to_string(std::int64_t(v)) : shortest(v); };
    return std::string(r.lo_open ? "(" : "[") + number(r.lo) + ", " + number(r.hi) + "]";
}

std::string limits_markdown() {
    std::string md = "| key | range | where, or what else |\n|---|---|---|\n";
    const auto row = [&](const std::string& key, const std::string& range, const std::string& note) {
        md += "| `" + key + "` | " + range + " |" + (note.empty() ? "" : " " + note) + " |\n";
    };
    for (const auto& r : key_ranges) row(r.key, range_text(r), r.note);
    row("outputs", "at most " + std::to_string(max_outputs) + " times", "each in (0, t_end]");
    row("name", "1 to " + std::to_string(max_name_length) + " characters",
        "letters, digits, `_`, `-` or `.`, not starting with `.` or `-`");
    md += "\n| what | limit |\n|---|---|\n";
    md += "| a scene file | " + size_text(scene_file_limits.max_bytes) + ", " + std::to_string(scene_file_limits.max_lines) +
          " lines; keys nested at most " + std::to_string(max_nesting) + " deep |\n";
    md += "| a CSV that `sph compare` or `--reference` reads | " + size_text(csv_limits.file.max_bytes) + ", " +
          std::to_string(csv_limits.file.max_lines) + " lines of at most " +
          std::to_string(csv_limits.file.max_line_length) + " bytes, " + std::to_string(csv_limits.max_columns) +
          " columns, values within ±" + shortest(csv_limits.max_magnitude) + " |\n";
    md += "| an output's name | at most the file system's NAME_MAX (255 bytes on most) less " +
          std::to_string(temporary_suffix_length()) + ", its temporary's suffix |\n";
    md += "| a `--reference` line on a figure | drawn whole up to " + std::to_string(reference_drawn_whole) +
          " rows, past that from " + std::to_string(reference_drawn_stretches) + " stretches of x |\n";
    md += "| the CSV that `sph bench --replot` reads | " + size_text(bench_csv_limits.max_bytes) + ", " +
          std::to_string(bench_csv_limits.max_lines) + " lines of at most " +
          std::to_string(bench_csv_limits.max_line_length) + " bytes |\n";
    md += "| a run, unless `--yes` | " + std::to_string(max_files_without_yes) + " files written, " +
          size_text(std::uintmax_t(max_bytes_without_yes)) + " written (estimated), " +
          shortest(max_seconds_without_yes / 60) + " minutes (estimated) |\n";
    return md;
}

}  // namespace sph
