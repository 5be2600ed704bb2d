# The learner's track: write a lesson's functions yourself, and checks that
# tell right from wrong (worksheet/README.md, "Do it yourself"; ./learn).
#
# The learner's copy of a lesson's files, lessons/NN_topic/yours/*.cpp (not
# committed), is made from the lesson's own by tools/skeleton.awk: each
# BEGIN SOLUTION ... END SOLUTION region becomes a line that says, when it
# runs, that it is not written yet. The checks of lesson NN
# (tests/learner/check_NN_topic.cpp) and the lesson programs link whichever
# copy of each lesson's functions is chosen (sph_function_set): the
# reference, the skeleton, the learner's own, a catalogued mistake or a
# correct variant from the lesson's manifest.
#
#   SPH_LEARNER_FROM=NN   the learner's own targets (build/yours/bin/):
#                         yours_checkMM and yours_lessonMM_topic, with the
#                         learner's functions from lesson NN up to MM and the
#                         reference's elsewhere (so a file that does not
#                         compile is blamed on its own lesson); ./learn sets it.
#   SPH_LEARNER_TESTS     the tests of the track itself (label learner).
add_library(sph_judge STATIC tests/learner/judge.cpp tests/learner/common.cpp)
target_include_directories(sph_judge PUBLIC tests/learner tests)   # (tests/: simpson.hpp)
target_link_libraries(sph_judge PUBLIC sph_lesson01_headers sph_solver PRIVATE sph_lesson_main)   # (src/course/learn_channel.hpp)
sph_precompiled(sph_judge)
foreach(n IN LISTS SPH_LEARNER_LESSONS)
  add_library(sph_judge${n} OBJECT tests/learner/check_${SPH_${n}_DIR}.cpp)
  sph_precompiled(sph_judge${n})
  target_link_libraries(sph_judge${n} PUBLIC sph_judge sph_lesson${n}_headers sph_solver sph_plain_steps)
endforeach()
# What ./learn shows of the learner's figures (tests/figure_compare.hpp).
add_executable(compare_figures tests/learner/compare_figures.cpp tests/figure_compare.cpp)
target_include_directories(compare_figures PRIVATE tests)
target_link_libraries(compare_figures PRIVATE sph_plot)
set_target_properties(compare_figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/yours/bin)
if(NOT (BUILD_TESTING AND SPH_LEARNER_TESTS))   # (then built only when ./learn asks)
  set_target_properties(sph_judge compare_figures PROPERTIES EXCLUDE_FROM_ALL TRUE)
  foreach(n IN LISTS SPH_LEARNER_LESSONS)
    set_target_properties(sph_judge${n} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endforeach()
endif()

# sph_learner_files(out root from to overwrite): "NN file..." for the
# lessons a learner writes from `from` to `to`, their files root/NN_topic/
# yours/FILE, written from the reference where missing (or, with
# `overwrite`, always: a copy there may be the learner's work otherwise).
function(sph_learner_files out root from to overwrite)
  set(files "")
  foreach(n IN LISTS SPH_LEARNER_LESSONS)
    if(n LESS from OR n GREATER to)
      continue()
    endif()
    list(APPEND files ${n})
    foreach(source IN LISTS SPH_${n}_SOURCES)
      file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${source})
      get_filename_component(name ${source} NAME)
      set(copy ${root}/${SPH_${n}_DIR}/yours/${name})
      list(APPEND files ${copy})
      if(EXISTS ${copy} AND NOT overwrite)
        continue()
      endif()
      file(MAKE_DIRECTORY ${root}/${SPH_${n}_DIR}/yours)
      execute_process(COMMAND awk -v lesson=${n} -v source=${relative} -f ${CMAKE_SOURCE_DIR}/tools/skeleton.awk ${source}
                      OUTPUT_FILE ${copy}.new ERROR_VARIABLE error RESULT_VARIABLE status)
      if(NOT status EQUAL 0)
        message(FATAL_ERROR "tools/skeleton.awk on ${relative}: ${error}")
      endif()
      file(COPY_FILE ${copy}.new ${copy} ONLY_IF_DIFFERENT)
      file(REMOVE ${copy}.new)
    endforeach()
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# The learner's own build. Their files are lessons/NN_topic/yours/; the
# build compiles the copies of them that ./learn stages before each build in
# build/yours/staged/lessons/NN_topic/yours/, writing a copy only when its
# bytes differ from the one there: so what is rebuilt follows what the files
# hold, not their times (a backup put back with mv, a save made during a
# compile, a link to an older file), and configuring never reads the
# learner's files. A copy missing there is made blank here. Every .cpp of
# theirs is built (a file of their own beside the lesson's too), with -g
# (./learn gives the debugger's command for a crash), the staged paths
# written as their files' (in the debugger and __FILE__), and an include
# that climbs out of the folder found from their folder, as beside their file.
# yours_uptoNN builds lesson NN's checks and program and those of the
# lessons before it that the learner writes, and compare_figures: one target,
# so that one ./learn asks make once.
set(SPH_LEARNER_FROM "" CACHE STRING "Build the learner's own targets, with their functions from this lesson on (a lesson whose manifest says learner = true; ./learn sets it)")
if(SPH_LEARNER_FROM)
  if(NOT SPH_LEARNER_FROM IN_LIST SPH_LEARNER_LESSONS)
    message(FATAL_ERROR "SPH_LEARNER_FROM=${SPH_LEARNER_FROM}: a lesson a learner writes, one of ${SPH_LEARNER_LESSONS}")
  endif()
  set(staged ${CMAKE_BINARY_DIR}/yours/staged/lessons)
  if(SPH_PRECOMPILED_HEADERS)   # (with -g: GCC will not take the course's header, compiled without it)
    add_library(sph_precompiled_learner OBJECT EXCLUDE_FROM_ALL ${CMAKE_BINARY_DIR}/precompiled/precompiled.cpp)
    target_link_libraries(sph_precompiled_learner PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
    target_precompile_headers(sph_precompiled_learner PRIVATE ${CMAKE_SOURCE_DIR}/src/sph/precompiled.hpp)
    target_compile_options(sph_precompiled_learner PRIVATE ${SPH_PRECOMPILED_FLAGS} -g)
  endif()
  set(upto "")
  set(files "")
  foreach(n IN LISTS SPH_LEARNER_LESSONS)
    set(dir ${SPH_${n}_DIR})
    sph_learner_files(blank ${staged} ${n} ${n} FALSE)   # (makes a missing copy blank)
    file(GLOB mine CONFIGURE_DEPENDS ${staged}/${dir}/yours/*.cpp)
    list(SORT mine)
    list(APPEND files ${n} ${mine})
    if(n LESS SPH_LEARNER_FROM)
      set(files "")
    endif()
    sph_function_set(functions yours ${files})
    if(TARGET sph_functions${n}_yours AND NOT n LESS SPH_LEARNER_FROM)
      set(target sph_functions${n}_yours)
      target_compile_options(${target} PRIVATE -g "-iquote${CMAKE_SOURCE_DIR}/lessons/${dir}/yours"
                             "-ffile-prefix-map=${staged}=${CMAKE_SOURCE_DIR}/lessons")
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE)
      if(SPH_PRECOMPILED_HEADERS)
        set_target_properties(${target} PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM sph_precompiled_learner)
        add_dependencies(${target} sph_precompiled_learner)
      endif()
    endif()
    set(program yours_lesson${dir})
    add_executable(yours_check${n} $<TARGET_OBJECTS:sph_judge${n}>)   # lesson n's checks, with them
    target_link_libraries(yours_check${n} PRIVATE sph_judge sph_judge${n} sph_plain_steps ${functions})
    sph_lesson(${program} ${n} "" ${functions})
    set_target_properties(yours_check${n} ${program} PROPERTIES EXCLUDE_FROM_ALL TRUE
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/yours/bin)
    set_target_properties(yours_check${n} PROPERTIES OUTPUT_NAME check${n})
    set_target_properties(${program} PROPERTIES OUTPUT_NAME lesson${dir})
    if(NOT n LESS SPH_LEARNER_FROM)
      list(APPEND upto yours_check${n} ${program})
      add_custom_target(yours_upto${n})
      add_dependencies(yours_upto${n} ${upto} compare_figures)
    endif()
  endforeach()
endif()

if(NOT (BUILD_TESTING AND SPH_LEARNER_TESTS))
  return()
endif()
# The tests of the track (label learner), from skeletons the build writes
# (under a path with lessons/ in it, as the learner's): the reference passes
# every lesson's checks; started at a lesson, its checks and its program stop
# at its first function with its own line; each catalogued mistake fails
# with its message, each variant passes.
set(skeletons ${CMAKE_BINARY_DIR}/learner/lessons)
# sph_learner_test(name regex n functions...): lesson n's checks linked with
# the functions given (build/learner/bin/), run as the test "learner: name",
# which passes when what they print matches (a hang fails by its time limit).
function(sph_learner_test name regex n)
  string(MAKE_C_IDENTIFIER "${name}" program)
  add_executable(learner_${program} $<TARGET_OBJECTS:sph_judge${n}>)
  target_link_libraries(learner_${program} PRIVATE sph_judge sph_judge${n} sph_plain_steps ${ARGN})
  set_target_properties(learner_${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/learner/bin)
  add_test(NAME "learner: ${name}" COMMAND learner_${program})
  set_tests_properties("learner: ${name}" PROPERTIES LABELS learner TIMEOUT 120 PASS_REGULAR_EXPRESSION "${regex}"
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endfunction()
foreach(n IN LISTS SPH_LEARNER_LESSONS)
  set(dir ${SPH_${n}_DIR})
  sph_learner_test("the reference passes lesson ${n}'s checks" "lesson ${n}: all [0-9]+ checks pass" ${n} ${SPH_FUNCTIONS})
  sph_learner_files(files ${skeletons} ${n} 99 TRUE)
  sph_function_set(functions skeleton ${files})
  set(not_written "lesson ${n}: [^\n]+, is not written yet \\(lessons/${dir}/yours/[a-z_]+\\.cpp:[0-9]+\\)")
  sph_learner_test("started at lesson ${n}, its checks say what to write first" "^${not_written}\n" ${n} ${functions})
  set(test "learner: started at lesson ${n}, its program says what to write first")
  sph_lesson(learner_start${n}_lesson ${n} "" ${functions})
  set_target_properties(learner_start${n}_lesson PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/learner/bin)
  add_test(NAME "${test}" COMMAND learner_start${n}_lesson ${CMAKE_BINARY_DIR}/learner/figures/start${n})
  set_tests_properties("${test}" PROPERTIES LABELS learner TIMEOUT 120 PASS_REGULAR_EXPRESSION "${not_written}"
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  foreach(k IN LISTS SPH_${n}_mistake)
    set(name ${SPH_${n}_mistake_${k}_name})
    set(file lessons/${dir}/${SPH_${n}_mistake_${k}_file})
    set(copy ${CMAKE_BINARY_DIR}/learner/mistakes/${name}/${file})
    sph_changed_copy(${copy} ${file} "${SPH_${n}_mistake_${k}_change}")   # (quoted: keeps a change to nothing)
    sph_function_set(functions mistake_${name} ${n} ${copy})
    sph_learner_test("mistake ${name}: lesson ${n}'s checks say what it is" "^lesson ${n}: ${SPH_${n}_mistake_${k}_message}"
                     ${n} ${functions})
  endforeach()
  foreach(k IN LISTS SPH_${n}_variant)
    set(name ${SPH_${n}_variant_${k}_name})
    sph_function_set(functions variant_${name} ${n}
                     ${CMAKE_SOURCE_DIR}/tests/learner/variants/${name}/${SPH_${n}_variant_${k}_file})
    sph_learner_test("variant ${name}: lesson ${n}'s checks pass it" "lesson ${n}: all [0-9]+ checks pass" ${n} ${functions})
  endforeach()
endforeach()

# ./learn under hostile learner code (tests/learner/test_learn.py): a clone
# of the course whose path has a space, configured and built once (the
# fixture), then each case on it, one at a time.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
set(suite ${CMAKE_BINARY_DIR}/learner/learn-suite)
set(driver ${CMAKE_SOURCE_DIR}/tests/learner/test_learn.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${driver})
set(test "learner: ./learn's clone, configured and built for the cases")
add_test(NAME "${test}" COMMAND ${Python3_EXECUTABLE} ${driver} setup ${CMAKE_SOURCE_DIR} ${suite})
set_tests_properties("${test}" PROPERTIES LABELS learner FIXTURES_SETUP learn_clone RESOURCE_LOCK learn_clone TIMEOUT 900)
execute_process(COMMAND ${Python3_EXECUTABLE} ${driver} list OUTPUT_VARIABLE cases RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "tests/learner/test_learn.py list: status ${status}")
endif()
string(REPLACE "\n" ";" cases "${cases}")   # a line each: the case's name, then what it holds
list(TRANSFORM cases REPLACE " .*$" "")
list(FILTER cases INCLUDE REGEX "^[a-z_]+$")
foreach(case IN LISTS cases)
  add_test(NAME "learner: ./learn, case ${case}" COMMAND ${Python3_EXECUTABLE} ${driver} case ${case} ${suite})
  set_tests_properties("learner: ./learn, case ${case}" PROPERTIES LABELS learner FIXTURES_REQUIRED learn_clone
                       RESOURCE_LOCK learn_clone TIMEOUT 300 SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "\nPASS\n")
endforeach()
