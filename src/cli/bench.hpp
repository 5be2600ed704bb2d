// `sph bench`: speed against error on the worksheet problem.
#pragma once

#include <filesystem>

namespace sph_cli {

// Runs the report and writes speed_vs_error.{png,csv,md} into out_dir.
// Returns the exit status.
int bench(bool quick, const std::filesystem::path& out_dir);

// Redraws speed_vs_error.png from the speed_vs_error.csv in out_dir, without
// measuring (after a change to the figure). Throws std::runtime_error naming
// the file (and line) when it cannot be read.
int replot(const std::filesystem::path& out_dir);

}  // namespace sph_cli
