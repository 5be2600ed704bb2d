# The tests: one doctest suite per lesson (tests/test_NN_topic.cpp ->
# test_lessonNN, label lessonNN), the suites beyond the lessons
# (tests/test_topic.cpp -> test_topic, label topic), the other OpenGL back
# end, the layers, and the perturbed copies (perturbations.cmake).
find_package(doctest REQUIRED)
include(doctest)

# The doctest main and the figure checks; the comparison itself without
# doctest, which the learner's loop uses too.
add_library(figure_compare STATIC figure_compare.cpp)
target_link_libraries(figure_compare PUBLIC sph_plot)
add_library(test_support STATIC test_main.cpp figure_check.cpp text_pattern.cpp)
target_link_libraries(test_support PUBLIC figure_compare doctest::doctest)
find_program(SPH_APNGDIS apngdis)   # an APNG decoder written by others, to check our animations against
if(NOT SPH_APNGDIS)
  set(SPH_APNGDIS "")
endif()
target_compile_definitions(test_support PUBLIC SPH_APNGDIS="${SPH_APNGDIS}"
  SPH_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-figures" SPH_FIGURES_DIR="${SPH_FIGURES_DIR}"
  SPH_OUTPUT_DIR="${SPH_OUTPUT_DIR}" SPH_BENCH_DIR="${SPH_BENCH_DIR}" SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPH_COMMAND="$<TARGET_FILE:sph_command>" SPH_BIN_DIR="$<TARGET_FILE_DIR:sph_command>")

# Each ctest test runs one doctest case by name; a name that CMake cannot
# pass on (a ';' splits it) would select no case and pass: it fails instead.
set(no_case_ran "test cases: 0 ")

# sph_lesson_test(target n suffix program functions...): lesson n's suite,
# linked with the course copy of that suffix (cmake/lessons.cmake) and the
# functions given, checking `program`. The program's path and the figures the manifest names
# come in a file of their own (figure_check.hpp), so that a perturbed
# suite links the main build's object of the suite itself.
function(sph_lesson_test target n suffix program)
  add_executable(${target} test_${SPH_${n}_DIR}.cpp)
  sph_precompiled(${target})
  target_link_libraries(${target} PRIVATE test_support sph_course${suffix} sph_plain_steps${suffix} ${ARGN})
  add_dependencies(${target} ${program})
  set(facts ${CMAKE_CURRENT_BINARY_DIR}/lesson_programs/${target}.cpp)
  file(GENERATE OUTPUT ${facts} CONTENT "// Written by the build (tests/CMakeLists.txt): the program ${target} checks.
namespace sph::test {
extern const char* const lesson_executable;
extern const char* const lesson_name;
extern const char* const lesson_figures;
const char* const lesson_executable = \"$<TARGET_FILE:${program}>\";
const char* const lesson_name = \"lesson${n}\";
const char* const lesson_figures = \"${SPH_${n}_figures}\";
}  // namespace sph::test
")
  target_sources(${target} PRIVATE ${facts})
  set_source_files_properties(${facts} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endfunction()
foreach(n IN LISTS SPH_LESSONS)
  sph_lesson_test(test_lesson${n} ${n} "" lesson${SPH_${n}_DIR} ${SPH_FUNCTIONS})
  doctest_discover_tests(test_lesson${n} TEST_PREFIX "lesson${n}: "
    PROPERTIES LABELS lesson${n} ENVIRONMENT "SPH_EXPECT_BACKEND=${SPH_RENDERER}" FAIL_REGULAR_EXPRESSION "${no_case_ran}")
endforeach()

# How many mutated inputs the fuzz test tries, and how many steps a run may
# take (the sanitizer build of .ci/setup tries fewer and shorter).
set(SPH_FUZZ_CASES 10000 CACHE STRING "Cases of the fuzz test")
set(SPH_FUZZ_MAX_STEPS 100 CACHE STRING "The fuzz test's step limit for each run")
# The book check runs again what the lesson suites run, to compare printed
# numbers with the book's: the sanitizer build does not build it.
option(SPH_BOOK_TESTS "Build the book check (label book)" ON)
file(GLOB other_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_[a-z]*.cpp)
list(REMOVE_ITEM other_sources test_main.cpp)
if(NOT SPH_BOOK_TESTS)
  list(REMOVE_ITEM other_sources test_book.cpp)
endif()
list(SORT other_sources)
foreach(source IN LISTS other_sources)
  string(REGEX REPLACE "^test_([a-z_]+)\\.cpp$" "\\1" topic ${source})
  # (An object library, which the renderer's suite links twice: once per back end.)
  add_library(test_${topic}_objects OBJECT ${source})
  sph_precompiled(test_${topic}_objects)
  target_link_libraries(test_${topic}_objects PUBLIC test_support sph_scene sph_course sph_plain_steps ${SPH_FUNCTIONS})
  add_executable(test_${topic})
  target_link_libraries(test_${topic} PRIVATE test_${topic}_objects)
  add_dependencies(test_${topic} sph_command)
  set(properties "")
  if(topic STREQUAL "fuzz")
    # It runs the command in forked workers: with every symbol bound at
    # start-up (-z now, LD_BIND_NOW), they need not each look them up. The
    # longest test, started first (COST), ends with the others.
    target_link_libraries(test_${topic}_objects PUBLIC sph_cli)
    target_link_options(test_${topic} PRIVATE -Wl,-z,now)
    target_compile_definitions(test_${topic}_objects PRIVATE SPH_FUZZ_DEFAULT_CASES=${SPH_FUZZ_CASES}
                                                     SPH_FUZZ_DEFAULT_MAX_STEPS=${SPH_FUZZ_MAX_STEPS})
    set(properties ENVIRONMENT_MODIFICATION LD_BIND_NOW=set:1 COST 1000)
  elseif(topic STREQUAL "scenes")
    # Its two-thread case shares the machine with another test: libgomp's
    # threads then sleep at a barrier instead of spinning (same results).
    set(properties ENVIRONMENT_MODIFICATION OMP_WAIT_POLICY=set:passive)
  elseif(topic STREQUAL "manifest")
    target_link_libraries(test_${topic}_objects PRIVATE tomlplusplus::tomlplusplus)
  elseif(topic STREQUAL "book")
    foreach(n IN LISTS SPH_LESSONS)   # (they run the lesson programs)
      add_dependencies(test_${topic} lesson${SPH_${n}_DIR})
    endforeach()
  endif()
  doctest_discover_tests(test_${topic} TEST_PREFIX "${topic}: "
    PROPERTIES LABELS ${topic} ENVIRONMENT "SPH_EXPECT_BACKEND=${SPH_RENDERER}" ${properties}
      FAIL_REGULAR_EXPRESSION "${no_case_ran}" TIMEOUT 1200)
endforeach()

# The other OpenGL back end, where both are installed: the lessons' programs
# and the renderer's suite linked once more with the other context (nothing
# compiled again), and their figure checks run on them (label other_backend).
option(SPH_OTHER_BACKEND_TESTS "Where both OpenGL back ends are installed, check the figures with the other one too" ON)
if(SPH_OTHER_RENDERER AND SPH_OTHER_BACKEND_TESTS)
  set(other ${SPH_OTHER_RENDERER})
  foreach(n IN LISTS SPH_LESSONS)
    set(program lesson${SPH_${n}_DIR})
    sph_lesson(${program}_${other} ${n} "" ${SPH_FUNCTIONS})
    set_target_properties(${program}_${other} PROPERTIES SPH_OTHER_BACKEND ON)
    add_dependencies(test_lesson${n} ${program}_${other})
    set(test "${other}: lesson${n}: figures match the committed expected figures")
    add_test(NAME "${test}" COMMAND test_lesson${n} "--test-case=figures match the committed expected figures")
    set_tests_properties("${test}" PROPERTIES LABELS other_backend FAIL_REGULAR_EXPRESSION "${no_case_ran}"
      ENVIRONMENT "SPH_EXPECT_BACKEND=${other};SPH_LESSON_UNDER_TEST=$<TARGET_FILE:${program}_${other}>")
  endforeach()
  add_executable(test_plot_${other})
  target_link_libraries(test_plot_${other} PRIVATE test_plot_objects)
  set_target_properties(test_plot_${other} PROPERTIES SPH_OTHER_BACKEND ON)
  doctest_discover_tests(test_plot_${other} TEST_PREFIX "${other}: plot: "
    PROPERTIES LABELS other_backend ENVIRONMENT "SPH_EXPECT_BACKEND=${other}" FAIL_REGULAR_EXPRESSION "${no_case_ran}")
endif()

# The layers hold (label layers): code built against the plotting layer
# cannot include the solver's headers, while the same file without that
# include builds.
foreach(check plot_includes_solver plot_alone)
  add_library(layer_${check} OBJECT EXCLUDE_FROM_ALL layers/${check}.cpp)
  target_link_libraries(layer_${check} PRIVATE sph_plot)
  add_test(NAME "layers: ${check}" COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_${check})
  set_tests_properties("layers: ${check}" PROPERTIES LABELS layers)
endforeach()
set_tests_properties("layers: plot_includes_solver" PROPERTIES PASS_REGULAR_EXPRESSION "sph/kernel.hpp: No such file or directory")

# The checks must be able to fail: the same tests against a deliberately
# broken course (label perturbed). The sanitizer build leaves them out: they
# test the tests, not the code.
option(SPH_PERTURBED_TESTS "Build the perturbed copies of the lessons and their tests" ON)
if(SPH_PERTURBED_TESTS)
  include(perturbations.cmake)
endif()
