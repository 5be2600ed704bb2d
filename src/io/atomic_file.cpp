#include "io/atomic_file.hpp"

#include <ext/stdio_filebuf.h>
#include <fcntl.h>
#include <signal.h>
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

// Removes NAME.tmp.PID files beside path whose process is gone.
void remove_stale_temporaries(const std::filesystem::path& path) {
    const std::string prefix = path.filename().string() + ".tmp.";
    const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.compare(0, prefix.size(), prefix) != 0 || name.size() == prefix.size()) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
        const pid_t pid = pid_t(std::stol(digits));
        if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), ec);
    }
}

// A new temporary beside path, opened for writing: created here (O_EXCL), so
// it is no file or link that was there before.
std::FILE* open_temporary(const std::filesystem::path& path, std::filesystem::path& tmp) {
    if (const auto why = not_replaceable(path)) fail(path, *why);
    remove_stale_temporaries(path);
    tmp = path;
    tmp += ".tmp." + std::to_string(::getpid());
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) {   // ours from an earlier write in this process, or a dead one with our pid
        ::unlink(tmp.c_str());
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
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
        std::fclose(f);
        forget_temporary(tmp, true);
        throw;
    }
    finish(f, tmp, path);
}

void remove_temporaries_on_signals() {
    for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) ::signal(sig, on_signal);
}

}  // namespace sph
