// Helpers for the tests that run the sph command (test_cli, test_hostile).
#pragma once

#include <doctest/doctest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace sph::test {

namespace fs = std::filesystem;

struct Result {
    int status;   // the exit status; -1 when the command did not exit (a signal)
    std::string out, err;
};

// The folder the commands run in: one per process, since ctest runs the
// cases in parallel.
inline const fs::path& work_dir() {
    static const fs::path d = [] {
        fs::path p = fs::path(SPH_TEST_OUTPUT_DIR) / ("commands-" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }();
    return d;
}

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs `sph ARGS` in the work folder (ARGS as a shell would split them),
// after the shell commands of `before` if any (e.g. "ulimit -f 20;"), and
// with its standard output sent to `stdout_to` if given (e.g. /dev/full;
// Result::out is then empty).
inline Result run_sph(const std::string& args, const std::string& before = "", const std::string& stdout_to = "") {
    const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
    std::ofstream(out, std::ios::trunc).flush();
    const std::string command = "cd '" + work_dir().string() + "' && " + before + " '" SPH_COMMAND "' " + args + " > '" +
                                (stdout_to.empty() ? out.string() : stdout_to) + "' 2> '" + err.string() + "' < /dev/null";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// A scene file in the work folder: the worksheet's, with one piece of text
// replaced (or a line added at the top).
inline std::string scene_with(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = slurp(fs::path(SPH_SOURCE_DIR) / "scenes" / "worksheet.toml");
    if (!from.empty()) {
        const auto at = text.find(from);
        REQUIRE_MESSAGE(at != std::string::npos, "no '" << from << "' in worksheet.toml");
        text.replace(at, from.size(), to);
    } else {
        text = to + "\n" + text;
    }
    const fs::path p = work_dir() / (name + ".toml");
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

struct Csv {
    std::string header;
    std::vector<std::vector<double>> values;
};

inline Csv read_csv(const fs::path& p) {
    std::ifstream in(p);
    Csv csv;
    std::getline(in, csv.header);
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
        csv.values.push_back(row);
    }
    return csv;
}

inline int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

// Every file below a folder, with its bytes: to show that nothing was
// written, removed or changed.
inline std::map<std::string, std::string> tree(const fs::path& dir) {
    std::map<std::string, std::string> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const auto status = it->symlink_status(ec);
        const std::string name = fs::relative(it->path(), dir, ec).string();
        if (fs::is_regular_file(status)) files[name] = slurp(it->path());
        else files[name] = fs::is_directory(status) ? "(folder)" : "(other)";
    }
    return files;
}

}  // namespace sph::test
