# One doctest executable per lesson: tests/test_NN_topic.cpp -> test_lessonNN,
# its cases labelled lessonNN (ctest --test-dir build -L lessonNN).
find_package(doctest REQUIRED)
include(doctest)

add_library(test_support STATIC test_main.cpp figure_check.cpp)
target_link_libraries(test_support PUBLIC sph doctest::doctest)
target_compile_definitions(test_support PUBLIC
  SPH_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-figures")

file(GLOB test_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_[0-9][0-9]_*.cpp)
list(SORT test_sources)
foreach(source IN LISTS test_sources)
  string(REGEX MATCH "^test_([0-9][0-9])_([a-z0-9_]+)\\.cpp$" _ ${source})
  set(number ${CMAKE_MATCH_1})
  set(topic ${CMAKE_MATCH_2})
  set(target test_lesson${number})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE test_support)
  # The figure checks run the lesson's own executable.
  if(TARGET lesson${number}_${topic})
    add_dependencies(${target} lesson${number}_${topic})
    target_compile_definitions(${target} PRIVATE
      SPH_LESSON_EXECUTABLE="$<TARGET_FILE:lesson${number}_${topic}>")
  endif()
  doctest_discover_tests(${target}
    TEST_PREFIX "lesson${number}: "
    PROPERTIES LABELS lesson${number} ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endforeach()
