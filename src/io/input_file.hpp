// Reading a file that a user names (a scene, a CSV), with its bounds set
// before a byte is read: only a regular file, opened so that it cannot
// block (a FIFO, a device or a folder is refused, never waited on), and at
// most so many bytes, lines and bytes in a line, counted as they are read
// (a file under /proc reports size 0 whatever it holds, so its stated size
// proves nothing). Nothing beyond a limit is kept in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sph {

struct InputLimits {
    std::uintmax_t max_bytes;       // the whole file
    std::size_t max_lines;          // lines, the last one with or without its newline
    std::size_t max_line_length;    // bytes in one line, its line break not counted
};

// Why a file was not read; the message starts with the name it was shown as.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What the file is meant to be, for the messages: "scene file" gives "no
// such scene file", "is a directory, not a scene file", ...
struct InputKind {
    std::string noun;
};

// Calls line(text, number) for each line of the file at path, numbered from
// 1, without its line break ("\n" or "\r\n"). Throws InputError, naming the
// file as `shown`, when it is not a regular file, cannot be read, or
// exceeds a limit; what line() throws passes through.
void read_lines(const std::filesystem::path& path, const std::string& shown, const InputKind& kind,
                const InputLimits& limits, const std::function<void(std::string_view, std::size_t)>& line);

// The file's bytes as they are (line breaks kept), within the same limits.
std::string read_text(const std::filesystem::path& path, const std::string& shown, const InputKind& kind,
                      const InputLimits& limits);

// A size as the messages and the docs give it: "1 MiB", "2 GiB", "1000 bytes".
std::string size_text(std::uintmax_t bytes);

}  // namespace sph
