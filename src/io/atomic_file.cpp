#include "io/atomic_file.hpp"

#include <ext/stdio_filebuf.h>
#include <fcntl.h>
#include <signal.h>
#include <limits.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sph {
namespace {

// The temporary being written, for the signal handlers: a fixed buffer, since
// a handler may only use async-signal-safe calls (unlink).
char active_temporary[4096];
volatile sig_atomic_t has_active_temporary = 0;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
    throw std::runtime_error(path.string() + ": cannot write: " + why);
}

// What a temporary's name adds to its target's: ".sph-tmp-" and random
// letters and digits, 36^12 (5e18) choices, so that a name already taken is
// met only by chance and O_EXCL then asks for another.
constexpr char temporary_marker[] = ".sph-tmp-";
constexpr std::size_t random_letters = 12;

std::string random_suffix() {
    static constexpr char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    unsigned char bytes[random_letters];
    std::size_t got = 0;
    while (got < sizeof bytes) {
        const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error(std::string("no random bytes for a temporary's name: ") + std::strerror(errno));
        got += std::size_t(n);
    }
    std::string s = temporary_marker;
    for (const unsigned char b : bytes) s += alphabet[b % 36];   // 256 = 7 x 36 + 4: a slight bias, no matter here
    return s;
}

// A new temporary beside path, opened for writing: created here (O_EXCL), so
// it is no file or link that was there before, and its name is ours alone.
std::FILE* open_temporary(const std::filesystem::path& path, std::filesystem::path& tmp) {
    if (const auto why = not_replaceable(path)) fail(path, *why);
    if (const auto why = name_too_long(path)) fail(path, *why);
    int fd = -1;
    for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
        tmp = path;
        tmp += random_suffix();
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) fail(path, std::strerror(errno));
    std::FILE* f = ::fdopen(fd, "wb");
    if (!f) {
        const int e = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(path, std::strerror(e));
    }
    const std::string s = tmp.string();
    if (s.size() < sizeof active_temporary) {
        std::memcpy(active_temporary, s.c_str(), s.size() + 1);
        has_active_temporary = 1;
    }
    return f;
}

void forget_temporary(const std::filesystem::path& tmp, bool remove) {
    has_active_temporary = 0;
    if (remove) ::unlink(tmp.c_str());
}

// Closes f (checking that every byte reached the file) and renames tmp over path.
void finish(std::FILE* f, const std::filesystem::path& tmp, const std::filesystem::path& path) {
    const bool written = std::fflush(f) == 0 && !std::ferror(f);
    const int e = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        forget_temporary(tmp, true);
        fail(path, std::strerror(written ? errno : e));
    }
    if (const auto why = not_replaceable(path)) {   // it became one while we wrote
        forget_temporary(tmp, true);
        fail(path, *why);
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int r = errno;
        forget_temporary(tmp, true);
        fail(path, std::strerror(r));
    }
    forget_temporary(tmp, false);
}

void on_signal(int sig) {
    if (has_active_temporary) ::unlink(active_temporary);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

}  // namespace

std::string temporary_prefix(const std::filesystem::path& path) { return path.filename().string() + temporary_marker; }

std::size_t temporary_suffix_length() { return sizeof temporary_marker - 1 + random_letters; }

std::optional<std::string> name_too_long(const std::filesystem::path& path) {
    const std::size_t extra = temporary_suffix_length();
    // The longest name the folder's file system takes (asked of the nearest
    // folder that exists: the rest may be created by the run), or POSIX's
    // usual 255 where it does not say.
    std::filesystem::path dir = path.parent_path();
    std::error_code ec;
    while (!dir.empty() && !std::filesystem::is_directory(dir, ec)) dir = dir.parent_path();
    const long asked = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
    const std::size_t name_max = asked > 0 ? std::size_t(asked) : 255;
    for (const auto& part : path.parent_path())
        if (part.native().size() > name_max)
            return "a folder's name is " + std::to_string(part.native().size()) + " bytes, over the file system's " +
                   std::to_string(name_max);
    const std::size_t name = path.filename().native().size();
    if (name + extra > name_max)
        return "the name is " + std::to_string(name) + " bytes, and with its temporary's suffix (" +
               std::to_string(extra) + " more) it would pass the file system's " + std::to_string(name_max) +
               ": give a name of at most " + std::to_string(name_max - extra) + " bytes";
    if (path.native().size() + extra >= PATH_MAX)
        return "the path is " + std::to_string(path.native().size()) + " bytes, and with its temporary's suffix it "
               "would reach PATH_MAX (" + std::to_string(PATH_MAX) + ")";
    return std::nullopt;
}

std::optional<std::string> not_replaceable(const std::filesystem::path& path) {
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0) return std::nullopt;   // nothing there (or not reachable: open says why)
    if (S_ISREG(st.st_mode)) return std::nullopt;
    if (S_ISDIR(st.st_mode)) return std::string("is a directory, expected a file name");
    if (S_ISLNK(st.st_mode))
        return std::string("is a symbolic link; it is not replaced by a file: give the path of the file it points to");
    if (S_ISFIFO(st.st_mode)) return std::string("is a FIFO, not a regular file; it is not replaced");
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return std::string("is a device, not a regular file; it is not replaced");
    return std::string("exists and is not a regular file; it is not replaced");
}

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
    std::filesystem::path tmp;
    std::FILE* f = open_temporary(path, tmp);
    {
        __gnu_cxx::stdio_filebuf<char> buffer(f, std::ios::out);
        std::ostream out(&buffer);
        try {
            write(out);
        } catch (...) {
            std::fclose(f);
            forget_temporary(tmp, true);
            throw;
        }
        out.flush();
        if (!out) {
            const int e = errno;
            std::fclose(f);
            forget_temporary(tmp, true);
            fail(path, std::strerror(e));
        }
    }   // the buffer does not close f: finish() does
    finish(f, tmp, path);
}

void write_file_atomically_c(const std::filesystem::path& path, const std::function<void(std::FILE*)>& write) {
    std::filesystem::path tmp;
    std::FILE* f = open_temporary(path, tmp);
    try {
        write(f);
    } catch (...) {
        // A writer that failed because the file did (a full disk, a size
        // limit) says so in its own words (libpng's are "Write Error"): the
        // system's reason, with the file's name.
        const int e = errno;
        const bool file_failed = std::ferror(f);
        std::fclose(f);
        forget_temporary(tmp, true);
        if (file_failed) fail(path, std::strerror(e));
        throw;
    }
    finish(f, tmp, path);
}

void remove_temporaries_on_signals() {
    for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) ::signal(sig, on_signal);
}

}  // namespace sph
