// The `sph` command (src/cli/sph_main.cpp).
#include "sph_main.hpp"

int main(int argc, char** argv) { return sph_cli::sph_main(argc, argv); }
