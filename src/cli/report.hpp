// `sph report`: the hard cases, every preset with the default physics and
// with the worksheet's scheme, measured against the exact solutions.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph_cli {

// Runs every preset twice and writes hard_cases.{md,csv,png} into out_dir;
// `sets` (--set KEY=VALUE) change the default physics' column; n, where
// given, replaces every preset's own N (a quick look; the committed report
// uses each preset's N).
// Returns the exit status (0: every row measured, whether or not a run broke
// down; breakdowns are rows of the report).
int report(const std::filesystem::path& out_dir, const std::vector<std::string>& sets = {},
           std::optional<int> n = std::nullopt);

}  // namespace sph_cli
