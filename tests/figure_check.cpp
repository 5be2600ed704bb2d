#include "figure_check.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>


namespace sph::test {

std::string run_lesson(const std::string& executable, const std::string& lesson) {
    // A folder of the program's own (lesson05_leapfrog, lesson05_leapfrog_kernel, ...):
    // the checks of two programs may run at once.
    const std::filesystem::path dir = std::filesystem::path(SPH_TEST_OUTPUT_DIR) / lesson /
                                      std::filesystem::path(executable).filename();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string command = "MESA_SHADER_CACHE_DISABLE=true '" + executable + "' '" + dir.string() +
                                "' > '" + (dir / "stdout.txt").string() + "'";
    const int status = std::system(command.c_str());
    INFO("command: " << command);
    REQUIRE(status == 0);
    return dir.string();
}

void check_lesson_figures() {
    std::vector<std::string> names;
    for (std::string rest = lesson_figures; !rest.empty();) {
        const auto end = rest.find(';');
        names.push_back(rest.substr(0, end));
        rest = end == std::string::npos ? "" : rest.substr(end + 1);
    }
    REQUIRE_MESSAGE(!names.empty(), lesson_name << "'s manifest names no figure");
    const char* under_test = std::getenv("SPH_LESSON_UNDER_TEST");
    const std::string dir = run_lesson(under_test && *under_test ? under_test : lesson_executable, lesson_name);
    // A figure the program draws and the manifest does not name is one no
    // check compares (and no list of the course shows).
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".png") {
            INFO(lesson_name << " draws " << name << ", which its manifest (lesson.toml, figures) does not name");
            CHECK(std::find(names.begin(), names.end(), name) != names.end());
        }
    }
    for (const auto& name : names) {
        REQUIRE_MESSAGE(std::filesystem::exists(std::filesystem::path(SPH_FIGURES_DIR) / name), "no expected figure " << name);
        REQUIRE_MESSAGE(std::filesystem::exists(std::filesystem::path(dir) / name), "the lesson did not write " << name);
        const auto d = compare_figure_files(std::filesystem::path(SPH_FIGURES_DIR) / name, std::filesystem::path(dir) / name);
        INFO(name << ": " << 100.0 * d.fraction << " % of pixels differ by more than " << d.tolerance.channel
                  << " levels (at most " << 100.0 * d.tolerance.pixel_fraction << " % may; " << d.renderers
                  << "); diff image: " << d.diff_path);
        CHECK(d.fraction <= d.tolerance.pixel_fraction);
        // Drawn by the back end ctest asked for (tests/CMakeLists.txt sets
        // SPH_EXPECT_BACKEND): the other back end's run checks nothing new
        // if its program drew with the build's own.
        if (const char* env = std::getenv("SPH_EXPECT_BACKEND"); env && *env) {
            const std::string backend = env;
            INFO(name << " was drawn by " << d.drawn_by << ", expected by " << backend);
            CHECK(drawn_with(d.drawn_by, backend));
        }
    }
}

}  // namespace sph::test
