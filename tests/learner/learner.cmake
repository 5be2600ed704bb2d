# The learner's track: write a lesson's functions yourself, and checks that
# tell right from wrong (worksheet/README.md, "Do it yourself"; ./learn).
#
# The learner's copy of a lesson's files (lessons/NN_topic/yours/*.cpp, not
# committed) is made from the lesson's own files by tools/skeleton.awk: each
# BEGIN SOLUTION ... END SOLUTION region becomes a line that says, when it
# runs, that it is not written yet. The learner's checks of lesson NN
# (tests/learner/check_NN_topic.cpp) and the lesson programs are linked
# with whichever copy of each lesson's functions is chosen (an object
# library per lesson, as the perturbed copies are): the reference, the
# skeleton, the learner's own, a catalogued mistake or a correct variant.
# So an edit of one of the learner's files recompiles that file only.
#
#   SPH_LEARNER_FROM=NN   the learner's own targets, yours_checkMM and
#                         yours_lessonMM_topic (build/yours/bin/), with the
#                         learner's functions from lesson NN up to lesson MM
#                         and the reference's before and after (so that a
#                         file that does not compile is blamed on its own
#                         lesson only); ./learn sets it. They compile the
#                         copies ./learn stages in build/yours/staged/, never
#                         the learner's files themselves (below).
#   SPH_LEARNER_TESTS     the tests of the track itself (label learner):
#                         every lesson started at itself fails with its own
#                         not-written line, the reference passes, every
#                         catalogued mistake fails with its message and
#                         every variant passes (tests/learner/catalogue.cmake).

# The lessons a learner writes and whose checks judge them: those whose
# manifest, lessons/NN_topic/lesson.toml, has the line `learner = true`
# (./learn reads the same line).
set(SPH_LEARNER_LESSONS "")
file(GLOB manifests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*/lesson.toml)
foreach(dir IN LISTS SPH_LESSON_DIRS)
  set(manifest ${CMAKE_SOURCE_DIR}/lessons/${dir}/lesson.toml)
  if(manifest IN_LIST manifests)
    file(STRINGS ${manifest} learner REGEX "^learner = true[ \t]*(#.*)?$")
    if(learner)
      string(SUBSTRING ${dir} 0 2 number)
      list(APPEND SPH_LEARNER_LESSONS ${number})
    endif()
  endif()
endforeach()

add_library(sph_judge STATIC ${CMAKE_SOURCE_DIR}/tests/learner/judge.cpp ${CMAKE_SOURCE_DIR}/tests/learner/common.cpp)
target_include_directories(sph_judge PUBLIC ${CMAKE_SOURCE_DIR}/tests/learner ${CMAKE_SOURCE_DIR}/tests)   # (tests/: simpson.hpp)
target_link_libraries(sph_judge PUBLIC sph_lesson01_headers sph_solver PRIVATE sph_lesson_main)   # (src/course/learn_channel.hpp)
sph_precompiled(sph_judge)
foreach(number IN LISTS SPH_LEARNER_LESSONS)
  set(dir ${SPH_LESSON_DIR_${number}})
  add_library(sph_judge${number} OBJECT ${CMAKE_SOURCE_DIR}/tests/learner/check_${dir}.cpp)
  sph_precompiled(sph_judge${number})
  target_link_libraries(sph_judge${number} PUBLIC sph_judge sph_lesson${number}_headers sph_solver sph_plain_steps)
endforeach()

# What ./learn shows of the learner's figures (tests/figure_compare.hpp).
add_executable(compare_figures ${CMAKE_SOURCE_DIR}/tests/learner/compare_figures.cpp ${CMAKE_SOURCE_DIR}/tests/figure_compare.cpp)
target_include_directories(compare_figures PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(compare_figures PRIVATE sph_plot)
set_target_properties(compare_figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/yours/bin)
# Without the track's own tests (the sanitizer build of .ci/setup), the
# checks and the comparison are built only when ./learn asks for them.
if(NOT (BUILD_TESTING AND SPH_LEARNER_TESTS))
  set_target_properties(sph_judge compare_figures PROPERTIES EXCLUDE_FROM_ALL TRUE)
  foreach(number IN LISTS SPH_LEARNER_LESSONS)
    set_target_properties(sph_judge${number} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endforeach()
endif()

# The learner's own functions are compiled with -g, and GCC takes a
# precompiled header only from a compile with the same debug information:
# so theirs is a header of their own, compiled once with -g (without it every
# learner's file would compile Eigen's headers again, seconds each save).
if(SPH_PRECOMPILED_HEADERS)
  add_library(sph_precompiled_learner OBJECT ${CMAKE_BINARY_DIR}/precompiled/precompiled.cpp)
  target_link_libraries(sph_precompiled_learner PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
  target_precompile_headers(sph_precompiled_learner PRIVATE ${CMAKE_SOURCE_DIR}/src/sph/precompiled.hpp)
  target_compile_options(sph_precompiled_learner PRIVATE ${SPH_PRECOMPILED_FLAGS} -g)
  set_target_properties(sph_precompiled_learner PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

# sph_learner_copy(out_var number kind root): the object library of lesson
# `number`'s functions compiled from the copies in root/NN_topic/yours/
# (same file names as the lesson's own), built at -O1 (a learner's edit
# compiles quickly, and their gaps leave parameters unused). Kind `yours`,
# the learner's own as ./learn stages them: every .cpp there (a file of their
# own beside the lesson's is built too), with -g (./learn tells them the
# debugger's command for a crash) and the staged copies' paths written as
# their files' (in the debugger's file and line, and __FILE__), and an
# include that climbs out of the folder ("../kernel.hpp") found from their
# folder in lessons/, as it would be beside their file.
function(sph_learner_copy out_var number kind root)
  set(dir ${SPH_LESSON_DIR_${number}})
  set(sources "")
  if(kind STREQUAL "yours")
    file(GLOB sources CONFIGURE_DEPENDS ${root}/${dir}/yours/*.cpp)
    list(SORT sources)
  else()
    foreach(source IN LISTS SPH_LESSON_SOURCES_${number})
      get_filename_component(name ${source} NAME)
      list(APPEND sources ${root}/${dir}/yours/${name})
    endforeach()
  endif()
  set(target sph_functions${number}_${kind})
  if(NOT TARGET ${target})
    sph_functions(${target} ${number} sph_solver ${sources})
    target_compile_options(${target} PRIVATE -O1 -Wno-unused-parameter)
    if(kind STREQUAL "yours")   # the learner's work in progress: built only when asked for
      target_compile_options(${target} PRIVATE -g "-iquote${CMAKE_SOURCE_DIR}/lessons/${dir}/yours"
                             "-ffile-prefix-map=${root}=${CMAKE_SOURCE_DIR}/lessons")
      if(SPH_PRECOMPILED_HEADERS)
        set_target_properties(${target} PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM sph_precompiled_learner)
        add_dependencies(${target} sph_precompiled_learner)
      endif()
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    endif()
  endif()
  set(${out_var} ${target} PARENT_SCOPE)
endfunction()

# sph_learner_set(out_var from kind root [number target ...]): every
# lesson's functions, the reference's before lesson `from` and root's copies
# (as `kind`) from it on, for the lessons a learner writes; then any pairs
# (number, object library) given replace those lessons'. from = 99: the
# reference's everywhere.
function(sph_learner_set out_var from kind root)
  set(replacements ${ARGN})
  set(set "")
  foreach(number IN LISTS SPH_LESSON_NUMBERS)
    set(target sph_functions${number})
    if(number IN_LIST SPH_LEARNER_LESSONS AND NOT number LESS from)
      sph_learner_copy(target ${number} ${kind} ${root})
    endif()
    list(FIND replacements ${number} at)
    if(at GREATER_EQUAL 0)
      math(EXPR at "${at} + 1")
      list(GET replacements ${at} target)
    endif()
    list(APPEND set ${target})
  endforeach()
  set(${out_var} ${set} PARENT_SCOPE)
endfunction()

# sph_learner_check(target number functions...): lesson `number`'s checks
# linked with the functions given.
function(sph_learner_check target number)
  add_executable(${target} $<TARGET_OBJECTS:sph_judge${number}>)
  target_link_libraries(${target} PRIVATE sph_judge sph_judge${number} sph_plain_steps sph_solver ${ARGN})
endfunction()

# sph_write_skeletons(root from overwrite): the learner's copy of every file
# of the lessons a learner writes, from lesson `from` on, as
# root/NN_topic/yours/FILE, made by the script ./learn uses; unless
# `overwrite`, a copy already there is left as it is (it may be the
# learner's work).
function(sph_write_skeletons root from overwrite)
  foreach(number IN LISTS SPH_LEARNER_LESSONS)
    if(number LESS from)
      continue()
    endif()
    set(dir ${SPH_LESSON_DIR_${number}})
    foreach(source IN LISTS SPH_LESSON_SOURCES_${number})
      file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${source})
      get_filename_component(name ${source} NAME)
      set(out ${root}/${dir}/yours/${name})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
      if(EXISTS ${out} AND NOT overwrite)
        continue()
      endif()
      file(MAKE_DIRECTORY ${root}/${dir}/yours)
      execute_process(COMMAND awk -v lesson=${number} -v source=${relative} -f ${CMAKE_SOURCE_DIR}/tools/skeleton.awk ${source}
                      OUTPUT_FILE ${out}.new ERROR_VARIABLE error RESULT_VARIABLE status)
      if(NOT status EQUAL 0)
        file(REMOVE ${out}.new)
        message(FATAL_ERROR "tools/skeleton.awk on ${relative}: ${error}")
      endif()
      file(COPY_FILE ${out}.new ${out} ONLY_IF_DIFFERENT)
      file(REMOVE ${out}.new)
    endforeach()
  endforeach()
endfunction()

# The learner's own build. Their files are lessons/NN_topic/yours/; the
# build compiles the copies of them that ./learn stages, before each build,
# in build/yours/staged/lessons/NN_topic/yours/, writing a copy only when
# its bytes differ from the one there: so what is rebuilt follows what the
# files hold, not their times (a backup put back with `mv`, a save made
# during a compile, a link to an older file), and configuring never reads
# the learner's files. A copy missing there is made blank here.
#
# yours_uptoNN builds lesson NN's checks and program and those of the
# lessons before it that the learner writes (one target, so that one
# ./learn asks make once), and compare_figures.
set(SPH_LEARNER_FROM "" CACHE STRING "Build the learner's own targets, with their functions from this lesson on (a lesson whose manifest says learner = true; ./learn sets it)")
if(SPH_LEARNER_FROM)
  if(NOT SPH_LEARNER_FROM IN_LIST SPH_LEARNER_LESSONS)
    message(FATAL_ERROR "SPH_LEARNER_FROM=${SPH_LEARNER_FROM}: a lesson a learner writes, one of ${SPH_LEARNER_LESSONS}")
  endif()
  set(staged ${CMAKE_BINARY_DIR}/yours/staged/lessons)
  sph_write_skeletons(${staged} ${SPH_LEARNER_FROM} FALSE)
  set(upto "")
  foreach(number IN LISTS SPH_LEARNER_LESSONS)
    set(dir ${SPH_LESSON_DIR_${number}})
    set(later "")   # the reference's functions for the lessons after this one
    foreach(other IN LISTS SPH_LEARNER_LESSONS)
      if(other GREATER number)
        list(APPEND later ${other} sph_functions${other})
      endif()
    endforeach()
    sph_learner_set(yours_set ${SPH_LEARNER_FROM} yours ${staged} ${later})
    sph_learner_check(yours_check${number} ${number} ${yours_set})
    sph_lesson_program(yours_lesson${dir} lesson${dir}_main ${yours_set})
    foreach(target yours_check${number} yours_lesson${dir})
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/yours/bin)
    endforeach()
    set_target_properties(yours_check${number} PROPERTIES OUTPUT_NAME check${number})
    set_target_properties(yours_lesson${dir} PROPERTIES OUTPUT_NAME lesson${dir})
    if(NOT number LESS SPH_LEARNER_FROM)
      list(APPEND upto yours_check${number} yours_lesson${dir})
      add_custom_target(yours_upto${number})
      add_dependencies(yours_upto${number} ${upto} compare_figures)
    endif()
  endforeach()
endif()

if(BUILD_TESTING AND SPH_LEARNER_TESTS)
  include(${CMAKE_SOURCE_DIR}/tests/learner/catalogue.cmake)
  # ./learn under hostile learner code (tests/learner/test_learn.py): a
  # clone of the course whose path has a space, configured and built once
  # (the fixture, about two minutes on 2 cores), then each case on it, one
  # at a time.
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)
  set(suite ${CMAKE_BINARY_DIR}/learner/learn-suite)
  set(driver ${CMAKE_SOURCE_DIR}/tests/learner/test_learn.py)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${driver})
  add_test(NAME "learner: ./learn's clone, configured and built for the cases" COMMAND ${Python3_EXECUTABLE} ${driver} setup ${CMAKE_SOURCE_DIR} ${suite})
  set_tests_properties("learner: ./learn's clone, configured and built for the cases" PROPERTIES LABELS learner
                       FIXTURES_SETUP learn_clone RESOURCE_LOCK learn_clone TIMEOUT 900)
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
endif()
