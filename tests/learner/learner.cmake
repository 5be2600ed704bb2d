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
target_link_libraries(sph_judge PUBLIC sph_lesson01_headers sph_solver)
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

set(SPH_LEARNER_FROM "" CACHE STRING "Build the learner's own targets, with their functions from this lesson on (./learn sets it)")
if(SPH_LEARNER_FROM)
  if(NOT SPH_LEARNER_FROM IN_LIST SPH_LEARNER_LESSONS)
    message(FATAL_ERROR "SPH_LEARNER_FROM=${SPH_LEARNER_FROM}: a lesson a learner writes, one of ${SPH_LEARNER_LESSONS}")
  endif()
  foreach(n IN LISTS SPH_LEARNER_LESSONS)
    sph_learner_files(files ${CMAKE_SOURCE_DIR}/lessons ${SPH_LEARNER_FROM} ${n} FALSE)
    sph_function_set(functions yours ${files})
    set(program yours_lesson${SPH_${n}_DIR})
    add_executable(yours_check${n} $<TARGET_OBJECTS:sph_judge${n}>)   # lesson n's checks, with them
    target_link_libraries(yours_check${n} PRIVATE sph_judge sph_judge${n} sph_plain_steps ${functions})
    sph_lesson(${program} ${n} "" ${functions})
    set_target_properties(yours_check${n} ${program} PROPERTIES EXCLUDE_FROM_ALL TRUE
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/yours/bin)
    set_target_properties(yours_check${n} PROPERTIES OUTPUT_NAME check${n})
    set_target_properties(${program} PROPERTIES OUTPUT_NAME lesson${SPH_${n}_DIR})
  endforeach()
  foreach(n IN LISTS SPH_LEARNER_LESSONS)   # (the learner's work in progress: built only when asked for)
    if(TARGET sph_functions${n}_yours)
      set_target_properties(sph_functions${n}_yours PROPERTIES EXCLUDE_FROM_ALL TRUE)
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
