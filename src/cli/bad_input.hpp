// The error for input the `sph` command refuses: one line on stderr and exit
// status 2 (sph_main.cpp), before anything is written. Shared by the files
// that check what they are given.
#pragma once

#include <stdexcept>

namespace sph_cli {

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace sph_cli
