// Lesson 01 (support): write an output file so that it is never seen half
// written. The bytes go to a temporary file beside the target, NAME.sph-tmp-
// followed by random letters and digits that this process chose and created
// (O_EXCL: never a file that was there), which is then renamed over it:
// rename is atomic on POSIX file systems, so a reader sees the old file or
// the new one, and a failed run leaves the old one untouched.
//
// The target must be a regular file or not exist: a directory, a device, a
// FIFO or a symbolic link is refused, not replaced. A temporary is removed
// only by the process that made it: when the write fails, and, through the
// handlers of remove_temporaries_on_signals(), when a signal that can be
// caught ends it. One left by kill -9 stays (no other process can tell it
// from a user's file for certain, so none removes it).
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

// How every temporary of a file at path begins ("NAME.sph-tmp-"), and the
// length that its suffix adds to NAME.
std::string temporary_prefix(const std::filesystem::path& path);
std::size_t temporary_suffix_length();

// Why a file cannot be written at path because its temporary's name or path
// would be too long for the file system (NAME_MAX of its folder, PATH_MAX),
// or nothing: known before any work is done, not after.
std::optional<std::string> name_too_long(const std::filesystem::path& path);

// From now on TERM, INT, HUP and QUIT remove the temporary file being
// written, if any, before the process ends as the signal would end it.
void remove_temporaries_on_signals();

}  // namespace sph
