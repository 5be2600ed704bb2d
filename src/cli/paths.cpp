// Output paths checked before anything is written (paths.hpp).
#include "paths.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <system_error>

#include "bad_input.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace fs = std::filesystem;

namespace sph_cli {
namespace {

// An output path must be writable before the run starts: its folder exists
// and really accepts a new file (tried, not guessed from permission bits,
// which root ignores and /proc or a read-only disk override).
bool can_create_in(const fs::path& dir) {
    const fs::path probe = dir / (".sph-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) return false;
    ::close(fd);
    ::unlink(probe.c_str());
    return true;
}

}  // namespace

void check_writable_file(const std::string& flag, const std::string& path) {
    const fs::path p(path);
    const std::string shown = flag + " " + sph::printable(path);
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (p.filename().empty()) throw BadInput(shown + ": expected a file name, not a folder");
    if (const auto why = sph::not_replaceable(p)) throw BadInput(shown + ": " + *why);
    if (const auto why = sph::name_too_long(p)) throw BadInput(shown + ": " + *why);
    if (!fs::is_directory(dir)) throw BadInput(shown + ": no such directory " + sph::printable(dir.string()));
    if (!can_create_in(dir)) throw BadInput(shown + ": cannot write in " + sph::printable(dir.string()));
}

void check_writable_dir(const std::string& flag, const std::string& path) {
    const fs::path p(path);
    const std::string shown = flag + " " + sph::printable(path);
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_directory(p, ec)) throw BadInput(shown + ": exists and is not a directory");
    fs::path existing = p;   // the nearest folder that exists must accept new entries
    while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
    if (existing.empty()) existing = ".";
    if (!can_create_in(existing)) throw BadInput(shown + ": cannot write in " + sph::printable(existing.string()));
}

bool same_file(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec), cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    if (!ca.empty() && ca == cb) return true;
    struct stat sa, sb;
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace sph_cli
