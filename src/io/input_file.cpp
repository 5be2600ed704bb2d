#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "io/text.hpp"

namespace sph {
namespace {

// Closes the descriptor however the reading ends.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

// Opens path for reading without blocking (O_NONBLOCK: a FIFO with no
// writer, or a device, would otherwise hold open() or read() for ever) and
// refuses anything but a regular file, by what the opened descriptor is, so
// that nothing can be swapped in between the check and the read.
int open_regular(const std::filesystem::path& path, const std::string& shown, const InputKind& kind) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        const int e = errno;
        if (e == ENOENT) throw InputError(shown + ": no such " + kind.noun);
        throw InputError(shown + ": cannot be read: " + std::strerror(e));
    }
    struct stat st;
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        throw InputError(shown + ": cannot be read: " + std::strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        const std::string what = S_ISDIR(st.st_mode)                           ? "is a directory, not a "
                                 : S_ISFIFO(st.st_mode)                        ? "is a FIFO, not a regular file, so not a "
                                 : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "is a device, not a regular file, so not a "
                                                                               : "is not a regular file, so not a ";
        throw InputError(shown + ": " + what + kind.noun);
    }
    return fd;
}

// Reads the file in pieces, counting bytes, lines and the length of the
// line under way against the limits; raw() sees every piece, line() every
// complete line (either may be empty).
void scan(const std::filesystem::path& path, const std::string& shown, const InputKind& kind,
          const InputLimits& limits, const std::function<void(std::string_view)>& raw,
          const std::function<void(std::string_view, std::size_t)>& line) {
    const Descriptor file{open_regular(path, shown, kind)};
    std::string buffer(std::size_t(1) << 16, '\0');
    std::string current;   // the line under way
    std::uintmax_t total = 0;
    std::size_t lines = 0;
    const auto too_long = [&] {
        return InputError(shown + ": line " + std::to_string(lines + 1) + " is over " +
                          std::to_string(limits.max_line_length) + " bytes, too long for a " + kind.noun);
    };
    const auto finish_line = [&] {
        if (!current.empty() && current.back() == '\r') current.pop_back();   // "\r\n" ends a line too
        if (current.size() > limits.max_line_length) throw too_long();
        ++lines;
        if (lines > limits.max_lines)
            throw InputError(shown + ": over " + std::to_string(limits.max_lines) + " lines, too many for a " + kind.noun);
        if (line) line(current, lines);
        current.clear();
    };
    for (;;) {
        const ssize_t got = ::read(file.fd, buffer.data(), buffer.size());
        if (got < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            if (e == EAGAIN || e == EWOULDBLOCK)
                throw InputError(shown + ": cannot be read without waiting, so not a " + kind.noun);
            throw InputError(shown + ": cannot be read: " + std::strerror(e));
        }
        if (got == 0) break;
        total += std::uintmax_t(got);
        if (total > limits.max_bytes)
            throw InputError(shown + ": over " + size_text(limits.max_bytes) + ", too large for a " + kind.noun);
        const std::string_view piece(buffer.data(), std::size_t(got));
        if (raw) raw(piece);
        for (std::size_t at = 0; at < piece.size();) {
            const std::size_t newline = piece.find('\n', at);
            current.append(piece.substr(at, (newline == std::string_view::npos ? piece.size() : newline) - at));
            if (current.size() > limits.max_line_length + 1) throw too_long();   // + 1: a "\r" before the "\n"
            if (newline == std::string_view::npos) break;
            finish_line();
            at = newline + 1;
        }
    }
    if (!current.empty()) finish_line();   // the last line, without a line break
}

}  // namespace

void read_lines(const std::filesystem::path& path, const std::string& shown, const InputKind& kind,
                const InputLimits& limits, const std::function<void(std::string_view, std::size_t)>& line) {
    scan(path, shown, kind, limits, {}, line);
}

std::string read_text(const std::filesystem::path& path, const std::string& shown, const InputKind& kind,
                      const InputLimits& limits) {
    std::string text;
    scan(path, shown, kind, limits, [&](std::string_view piece) { text.append(piece); }, {});
    return text;
}

std::string size_text(std::uintmax_t bytes) {
    constexpr std::uintmax_t GiB = std::uintmax_t(1) << 30, MiB = std::uintmax_t(1) << 20, KiB = std::uintmax_t(1) << 10;
    if (bytes >= GiB && bytes % GiB == 0) return std::to_string(bytes / GiB) + " GiB";
    if (bytes >= MiB && bytes % MiB == 0) return std::to_string(bytes / MiB) + " MiB";
    if (bytes >= KiB && bytes % KiB == 0) return std::to_string(bytes / KiB) + " KiB";
    return std::to_string(bytes) + " bytes";
}

}  // namespace sph
