# One doctest executable per lesson: tests/test_NN_topic.cpp -> test_lessonNN,
# its cases labelled lessonNN (ctest --test-dir build -L lessonNN).
find_package(doctest REQUIRED)
include(doctest)

# The doctest main and the figure checks (plotting only); the comparison
# itself without doctest, which the learner's command uses too.
add_library(figure_compare STATIC figure_compare.cpp)
target_link_libraries(figure_compare PUBLIC sph_plot)
add_library(test_support STATIC test_main.cpp figure_check.cpp text_pattern.cpp)
target_link_libraries(test_support PUBLIC figure_compare doctest::doctest)
target_compile_definitions(test_support PUBLIC
  SPH_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-figures" SPH_FIGURES_DIR="${SPH_FIGURES_DIR}"
  SPH_OUTPUT_DIR="${SPH_OUTPUT_DIR}" SPH_BENCH_DIR="${SPH_BENCH_DIR}")

# Each ctest test runs one doctest case by name. A name that CMake cannot pass
# on (a ';' splits a CMake list) would select no case and pass without
# running anything: such a test fails instead.
set(no_case_ran "test cases: 0 ")

# An APNG decoder written by others (Debian's apngdis), to check our
# animations against: .ci/setup installs it.
find_program(SPH_APNGDIS apngdis)
if(NOT SPH_APNGDIS)
  set(SPH_APNGDIS "")
endif()

# A lesson's test executable, built against a course library, the steps and
# the lessons' functions (the real ones, or perturbed copies), whose figure
# checks run the given lesson executable.
function(sph_lesson_test target source course plain lesson)
  add_executable(${target} ${source})
  sph_precompiled(${target})
  target_link_libraries(${target} PRIVATE test_support ${course} ${plain} ${ARGN})
  target_compile_definitions(${target} PRIVATE SPH_APNGDIS="${SPH_APNGDIS}")
  if(TARGET ${lesson})
    add_dependencies(${target} ${lesson})
    # The program's path, in a file of its own (tests/figure_check.hpp,
    # lesson_executable): the suite's own object does not depend on it.
    set(path_source ${CMAKE_CURRENT_BINARY_DIR}/lesson_executables/${target}.cpp)
    file(GENERATE OUTPUT ${path_source} CONTENT
      "// Written by the build (sph_lesson_test, tests/CMakeLists.txt): the lesson program ${target} checks.
namespace sph::test {
extern const char* const lesson_executable;
const char* const lesson_executable = \"$<TARGET_FILE:${lesson}>\";
}  // namespace sph::test
")
    target_sources(${target} PRIVATE ${path_source})
    set_source_files_properties(${path_source} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()

file(GLOB test_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_[0-9][0-9]_*.cpp)
list(SORT test_sources)
foreach(source IN LISTS test_sources)
  string(REGEX MATCH "^test_([0-9][0-9])_([a-z0-9_]+)\\.cpp$" _ ${source})
  set(number ${CMAKE_MATCH_1})
  set(topic ${CMAKE_MATCH_2})
  sph_lesson_test(test_lesson${number} ${source} sph_course sph_plain_steps lesson${number}_${topic} ${SPH_FUNCTIONS})
  doctest_discover_tests(test_lesson${number}
    TEST_PREFIX "lesson${number}: "
    PROPERTIES LABELS lesson${number} ENVIRONMENT "SPH_EXPECT_BACKEND=${SPH_RENDERER}"
      FAIL_REGULAR_EXPRESSION "${no_case_ran}")
endforeach()

# How many mutated inputs the fuzz test tries, and how many steps a run may
# take (the sanitizer build of .ci/setup, where each costs ten times as much,
# tries fewer and shorter).
set(SPH_FUZZ_CASES 10000 CACHE STRING "Cases of the fuzz test")
set(SPH_FUZZ_MAX_STEPS 100 CACHE STRING "The fuzz test's step limit for each run")

# Suites beyond the lessons: tests/test_topic.cpp -> test_topic, label topic
# (plot: the figure renderer; scenes: the presets and the stability contract;
# cli: the sph command; hostile: bad input and faults; fuzz: mutated input;
# book: the book's quoted numbers and code against its commands and files).
file(GLOB other_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_[a-z]*.cpp)
list(REMOVE_ITEM other_sources test_main.cpp)   # doctest's main, in test_support
# The book check runs again what the lesson suites run, to compare the
# printed numbers with the book's: the sanitizer build of .ci/setup, which
# does not run it, does not build it either.
option(SPH_BOOK_TESTS "Build the book check (label book)" ON)
if(NOT SPH_BOOK_TESTS)
  list(REMOVE_ITEM other_sources test_book.cpp)
endif()
list(SORT other_sources)
foreach(source IN LISTS other_sources)
  string(REGEX REPLACE "^test_([a-z_]+)\\.cpp$" "\\1" topic ${source})
  # (Compiled into an object library, test_TOPIC_objects, that the
  # renderer's suite links twice: with each OpenGL back end, below.)
  add_library(test_${topic}_objects OBJECT ${source})
  sph_precompiled(test_${topic}_objects)
  target_link_libraries(test_${topic}_objects PUBLIC test_support sph_scene sph_course sph_plain_steps ${SPH_FUNCTIONS})
  target_compile_definitions(test_${topic}_objects PRIVATE SPH_APNGDIS="${SPH_APNGDIS}")
  add_executable(test_${topic})
  target_link_libraries(test_${topic} PRIVATE test_${topic}_objects)
  set(topic_properties "")
  if(topic STREQUAL "fuzz")
    # It runs the command in forked workers of one process; with every
    # symbol bound at start-up, they need not each look up the same ones:
    # the program's (-z now) and, through LD_BIND_NOW in its ctest
    # environment below, every library's (about a twentieth of the test's
    # time: 3000 cases, three runs each way, 6.1 s against 6.4).
    target_link_libraries(test_${topic}_objects PUBLIC sph_cli)
    target_link_options(test_${topic} PRIVATE -Wl,-z,now)
    target_compile_definitions(test_${topic}_objects PRIVATE SPH_FUZZ_DEFAULT_CASES=${SPH_FUZZ_CASES}
                                                     SPH_FUZZ_DEFAULT_MAX_STEPS=${SPH_FUZZ_MAX_STEPS})
    # The longest test by far, on one core while the rest share the other:
    # started first (ctest starts the costliest first), it ends with them
    # instead of running alone at the end.
    set(topic_properties ENVIRONMENT_MODIFICATION LD_BIND_NOW=set:1 COST 1000)
  endif()
  if(topic STREQUAL "scenes")
    # Its OpenMP case runs two threads while another test has the second
    # core: libgomp's default lets a thread spin at each barrier, waiting for
    # one that is not running. Told to sleep instead (OMP_WAIT_POLICY), the
    # case takes 1.5 s of CPU rather than 23 s, the same results to the bit.
    set(topic_properties ENVIRONMENT_MODIFICATION OMP_WAIT_POLICY=set:passive)
  endif()
  if(topic STREQUAL "book")
    # It runs the commands the book gives: sph and the lessons it quotes.
    add_dependencies(test_${topic} lesson02_density lesson03_pressure lesson04_viscosity lesson05_leapfrog lesson06_adaptive_h
                                    lesson07_conductivity lesson08_viscosity_switch lesson10_godunov
                                    lesson11_pressure_energy)
    target_compile_definitions(test_${topic}_objects PRIVATE SPH_BIN_DIR="$<TARGET_FILE_DIR:sph_command>")
  endif()
  add_dependencies(test_${topic} sph_command)
  target_compile_definitions(test_${topic}_objects PRIVATE SPH_COMMAND="$<TARGET_FILE:sph_command>"
    SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  doctest_discover_tests(test_${topic}
    TEST_PREFIX "${topic}: "
    PROPERTIES LABELS ${topic} ENVIRONMENT "SPH_EXPECT_BACKEND=${SPH_RENDERER}" ${topic_properties}
      FAIL_REGULAR_EXPRESSION "${no_case_ran}" TIMEOUT 1200)
endforeach()

# The other OpenGL back end, where both are installed (SPH_OTHER_RENDERER,
# CMakeLists.txt): the lessons' programs and the renderer's suite linked once
# more with the other context (no file compiled again), and their figure
# checks run on them (label other_backend): "osmesa" and "egl" must draw
# the same figures.
option(SPH_OTHER_BACKEND_TESTS "Where both OpenGL back ends are installed, check the figures with the other one too" ON)
if(SPH_OTHER_RENDERER AND SPH_OTHER_BACKEND_TESTS)
  set(other ${SPH_OTHER_RENDERER})
  foreach(dir IN LISTS SPH_LESSON_DIRS)
    string(SUBSTRING ${dir} 0 2 number)
    sph_lesson_program(lesson${dir}_${other} lesson${dir}_main ${SPH_FUNCTIONS})
    set_target_properties(lesson${dir}_${other} PROPERTIES SPH_OTHER_BACKEND ON)
    add_dependencies(test_lesson${number} lesson${dir}_${other})
    # Every figure check of the lesson's suite ("figures match ...",
    # "lesson NN's figure matches ..."), on the program drawn with the other
    # back end (tests/figure_check.cpp, SPH_LESSON_UNDER_TEST).
    set(test "${other}: lesson${number}: its figures match the expected ones")
    add_test(NAME "${test}" COMMAND test_lesson${number} "--test-case=*figure*match*")
    set_tests_properties("${test}" PROPERTIES LABELS other_backend FAIL_REGULAR_EXPRESSION "${no_case_ran}"
      ENVIRONMENT "SPH_EXPECT_BACKEND=${other};SPH_LESSON_UNDER_TEST=$<TARGET_FILE:lesson${dir}_${other}>")
  endforeach()
  add_executable(test_plot_${other})
  target_link_libraries(test_plot_${other} PRIVATE test_plot_objects)
  set_target_properties(test_plot_${other} PROPERTIES SPH_OTHER_BACKEND ON)
  doctest_discover_tests(test_plot_${other}
    TEST_PREFIX "${other}: plot: "
    PROPERTIES LABELS other_backend ENVIRONMENT "SPH_EXPECT_BACKEND=${other}"
      FAIL_REGULAR_EXPRESSION "${no_case_ran}")
endif()

# The layers hold (label "layers"): code built against the plotting layer
# cannot include the solver's headers, while the same file without that
# include builds.
foreach(check plot_includes_solver plot_alone)
  add_library(layer_${check} OBJECT EXCLUDE_FROM_ALL layers/${check}.cpp)
  target_link_libraries(layer_${check} PRIVATE sph_plot)
  add_test(NAME "layers: ${check}" COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_${check})
endforeach()
set_tests_properties("layers: plot_includes_solver" PROPERTIES LABELS layers
  PASS_REGULAR_EXPRESSION "sph/kernel.hpp: No such file or directory")
set_tests_properties("layers: plot_alone" PROPERTIES LABELS layers)

# The checks must be able to fail: the same tests against a deliberately
# broken solver (label "perturbed"). The sanitizer build of .ci/setup leaves
# them out: they test the tests, not the code.
option(SPH_PERTURBED_TESTS "Build the perturbed copies of the lessons and their tests" ON)
if(SPH_PERTURBED_TESTS)
  include(perturbations.cmake)
endif()
