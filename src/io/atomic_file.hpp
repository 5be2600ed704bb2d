// Lesson 01 (support): write an output file so that it is never seen half
// written. The bytes go to a temporary file beside the target, NAME.tmp.PID,
// which is then renamed over it: rename is atomic on POSIX file systems, so a
// reader sees the old file or the new one, and a failed run leaves the old
// one untouched.
//
// The target must be a regular file or not exist: a directory, a device, a
// FIFO or a symbolic link is refused, not replaced. A temporary left by a
// process that no longer runs (kill -9) is removed the next time the same
// file is written; one left by a signal that can be caught is removed by the
// handlers of remove_temporaries_on_signals().
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace sph {

// Calls write(stream) on a temporary file and renames it to path. Throws
// std::runtime_error naming path, and why, when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// The same for writers that need a C FILE* (libpng).
void write_file_atomically_c(const std::filesystem::path& path,
                             const std::function<void(std::FILE*)>& write);

// Why an output could not replace what is at path, or nothing when it can:
// path does not exist or is a regular file.
std::optional<std::string> not_replaceable(const std::filesystem::path& path);

// From now on TERM, INT, HUP and QUIT remove the temporary file being
// written, if any, before the process ends as the signal would end it.
void remove_temporaries_on_signals();

}  // namespace sph
