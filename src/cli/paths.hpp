// The checks of output paths, made before anything is written so that a bad
// one is refused at the start, not found out at the end.
#pragma once

#include <filesystem>
#include <string>

namespace sph_cli {

// An output file: its folder exists and takes new files, and what is there
// now, if anything, is a regular file that the output may replace. Throws
// BadInput naming `flag` and the path.
void check_writable_file(const std::string& flag, const std::string& path);

// An output folder: not something else already, and the nearest folder of
// it that exists takes new entries. Throws BadInput naming `flag`.
void check_writable_dir(const std::string& flag, const std::string& path);

// Two paths that name the same file: the same path once links and dots are
// resolved (the folders need not exist yet), or, where both exist, the same
// file by its device and inode (a hard link).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace sph_cli
