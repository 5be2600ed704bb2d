// The `sph` command as a function, so that a test can run it many times in
// one process (tests/test_fuzz.cpp); src/cli/main.cpp is the program.
#pragma once

namespace sph_cli {

// Parses the command line and runs it; returns the exit status (0 done, 2 bad
// input, 3 the flow broke down, 1 anything else).
int sph_main(int argc, char** argv);

}  // namespace sph_cli
