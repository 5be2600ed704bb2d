// doctest's main for every suite. Mesa would keep a shader cache under
// $HOME/.cache for each GL program; the tests say not to here, so that ctest
// can pass each suite one variable of its own (doctest_discover_tests gives
// a test one ENVIRONMENT entry: a list of two is split).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>

int main(int argc, char** argv) {
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    doctest::Context context(argc, argv);
    return context.run();
}
