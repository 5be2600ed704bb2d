// Lesson 01 (support): write an output file so that it is never seen half
// written. The bytes go to a temporary file beside the target, which is then
// renamed over it: rename is atomic on POSIX file systems, so a reader sees the
// old file or the new one, and a failed run leaves the old one untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace sph {

// Calls write(stream) on a temporary file and renames it to path. Throws
// std::runtime_error naming path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// The same for writers that need a C FILE* (libpng).
void write_file_atomically_c(const std::filesystem::path& path,
                             const std::function<void(std::FILE*)>& write);

}  // namespace sph
