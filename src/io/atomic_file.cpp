#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace sph {
namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
    // The process id keeps two runs writing the same file from sharing a
    // temporary name.
    auto tmp = path;
    tmp += ".tmp." + std::to_string(::getpid());
    return tmp;
}

void rename_into_place(const std::filesystem::path& tmp, const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(path.string() + ": cannot write: " + ec.message());
    }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
    const auto tmp = temporary_beside(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
        try {
            write(out);
        } catch (...) {
            out.close();
            std::filesystem::remove(tmp);
            throw;
        }
        out.flush();
        if (!out) {
            out.close();
            std::filesystem::remove(tmp);
            throw std::runtime_error(path.string() + ": write failed");
        }
    }
    rename_into_place(tmp, path);
}

void write_file_atomically_c(const std::filesystem::path& path,
                             const std::function<void(std::FILE*)>& write) {
    const auto tmp = temporary_beside(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
    try {
        write(f);
    } catch (...) {
        std::fclose(f);
        std::filesystem::remove(tmp);
        throw;
    }
    if (std::fclose(f) != 0) {
        std::filesystem::remove(tmp);
        throw std::runtime_error(path.string() + ": write failed");
    }
    rename_into_place(tmp, path);
}

}  // namespace sph
