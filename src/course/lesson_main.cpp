#include "course/lesson_main.hpp"

#include "course/learn_channel.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

namespace sph {

int run_lesson(int argc, char** argv, const std::function<void(const std::filesystem::path&)>& body) {
    const std::string program = std::filesystem::path(argv[0]).filename().string();
    if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
        std::cerr << "usage: " << program << " [FIGURES_DIR]   (default: " << SPH_OUTPUT_DIR << ")\n";
        return argc > 2 ? 2 : 0;
    }
    const std::filesystem::path figures = argc == 2 ? argv[1] : SPH_OUTPUT_DIR;
    // Run by ./learn: the record that the body returned, the only sign that
    // it drew every figure (src/course/learn_channel.hpp).
    const auto& channel = course::LearnChannel::get();
    try {
        std::error_code ec;
        std::filesystem::create_directories(figures, ec);
        if (ec) throw std::runtime_error(figures.string() + ": cannot create the figures directory: " + ec.message());
        body(figures);
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        channel.record("end", "error");
        return 1;
    }
    channel.record("end", "drawn");
    return 0;
}

}  // namespace sph
