# The lessons. Each is a folder, lessons/NN_topic/: its program (main.cpp),
# its functions (every other .cpp, one function per equation, declared in the
# .hpp beside it) and its manifest, lesson.toml, which says what the lesson
# is, what it draws, what a learner writes and what must fail when the
# course is perturbed. Each manifest is read (by tools/manifest.awk) into
# variables SPH_NN_key, and every lesson is then built alike.
set(SPH_LESSONS "")           # the lessons' numbers, in order
set(SPH_LEARNER_LESSONS "")   # those a learner writes (learner = true)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/manifest.awk)
file(GLOB dirs RELATIVE ${CMAKE_SOURCE_DIR}/lessons CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*)
list(SORT dirs)
foreach(dir IN LISTS dirs)
  if(NOT IS_DIRECTORY ${CMAKE_SOURCE_DIR}/lessons/${dir})
    continue()
  elseif(NOT dir MATCHES "^([0-9][0-9])_[a-z0-9_]+$" OR NOT EXISTS ${CMAKE_SOURCE_DIR}/lessons/${dir}/lesson.toml)
    message(FATAL_ERROR "lessons/${dir}: a lesson is a folder NN_topic holding a lesson.toml (CONTRIBUTING.md)")
  endif()
  set(n ${CMAKE_MATCH_1})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/${dir}/lesson.toml)
  execute_process(COMMAND awk -v prefix=SPH_${n}_ -f tools/manifest.awk lessons/${dir}/lesson.toml
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE manifest ERROR_VARIABLE error RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${error}")
  endif()
  file(WRITE ${CMAKE_BINARY_DIR}/manifests/${n}.cmake "${manifest}")
  include(${CMAKE_BINARY_DIR}/manifests/${n}.cmake)
  set(SPH_${n}_DIR ${dir})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  set(SPH_${n}_SOURCES ${sources})
  list(APPEND SPH_LESSONS ${n})
  if(SPH_${n}_learner)
    list(APPEND SPH_LEARNER_LESSONS ${n})
  endif()
endforeach()

# A lesson's headers are reachable from its own code and the later lessons'
# only: each lesson has an include root holding one link, to its folder, and
# sph_lessonNN_headers gives the roots of the lessons up to NN
# (#include "lessons/01_kernel/kernel.hpp").
set(previous "")
foreach(n IN LISTS SPH_LESSONS)
  set(root ${SPH_INCLUDE_ROOTS}/lesson${n})
  file(MAKE_DIRECTORY ${root}/lessons)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lessons/${SPH_${n}_DIR} ${root}/lessons/${SPH_${n}_DIR} SYMBOLIC)
  add_library(sph_lesson${n}_headers INTERFACE)
  target_include_directories(sph_lesson${n}_headers INTERFACE ${root})
  target_link_libraries(sph_lesson${n}_headers INTERFACE ${previous})
  set(previous sph_lesson${n}_headers)
endforeach()

# The solver, the course's library, the steps and each lesson's functions
# (an object library each, so that a program or a test is given the set it
# links): sph_course_copy(suffix [NN file... ...]) builds them all as
# sph_solverSUFFIX, sph_courseSUFFIX, sph_plain_stepsSUFFIX and
# sph_functionsNNSUFFIX, lesson NN's from the files given after it if any,
# and sets SPH_FUNCTIONSSUFFIX to the functions' list. The main build's
# suffix is empty; tests/perturbations.cmake builds copies against a
# changed header, at -O1 (built for what they show, not for speed).
function(sph_course_copy suffix)
  set(changed "")
  foreach(arg IN LISTS ARGN)
    if(arg MATCHES "^[0-9][0-9]$")
      set(n ${arg})
      list(APPEND changed ${n})
    else()
      list(APPEND files_${n} ${arg})
    endif()
  endforeach()
  add_library(sph_solver${suffix} ${SPH_SOLVER_SOURCES})
  sph_layer(sph_solver${suffix} sph)
  sph_precompiled(sph_solver${suffix} solver)
  target_compile_options(sph_solver${suffix} PRIVATE ${SPH_SOLVER_FLAGS})
  target_link_libraries(sph_solver${suffix} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
  add_library(sph_course${suffix} ${CMAKE_SOURCE_DIR}/src/course/figures.cpp)
  sph_layer(sph_course${suffix} course)
  target_link_libraries(sph_course${suffix} PUBLIC sph_solver${suffix} sph_plot sph_io)
  add_library(sph_plain_steps${suffix} OBJECT ${CMAKE_SOURCE_DIR}/src/course/plain_steps.cpp)
  target_include_directories(sph_plain_steps${suffix} PUBLIC ${SPH_INCLUDE_ROOTS}/course)
  list(GET SPH_LESSONS -1 last)
  target_link_libraries(sph_plain_steps${suffix} PUBLIC sph_lesson${last}_headers sph_solver${suffix})
  set(targets sph_course${suffix} sph_plain_steps${suffix})
  set(functions "")
  foreach(n IN LISTS SPH_LESSONS)
    if(NOT n IN_LIST changed)
      set(files_${n} ${SPH_${n}_SOURCES})
    endif()
    add_library(sph_functions${n}${suffix} OBJECT ${files_${n}})
    target_link_libraries(sph_functions${n}${suffix} PUBLIC sph_lesson${n}_headers sph_solver${suffix})
    list(APPEND targets sph_functions${n}${suffix})
    list(APPEND functions sph_functions${n}${suffix})
  endforeach()
  foreach(target IN LISTS targets)
    sph_precompiled(${target})
  endforeach()
  if(suffix)
    foreach(target IN LISTS targets ITEMS sph_solver${suffix})
      target_compile_options(${target} PRIVATE -O1)
    endforeach()
  endif()
  set(SPH_FUNCTIONS${suffix} ${functions} PARENT_SCOPE)
endfunction()
file(GLOB SPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/sph/*.cpp)
sph_course_copy("")

# sph_function_set(out tag [NN file... ...]): the main build's functions,
# but lesson NN's, if named, compiled from the files after it (at -O1, as
# sph_functionsNN_tag): a learner's own, a catalogued mistake, a wrong function.
function(sph_function_set out tag)
  set(changed "")
  foreach(arg IN LISTS ARGN)
    if(arg MATCHES "^[0-9][0-9]$")
      set(n ${arg})
      list(APPEND changed ${n})
    else()
      list(APPEND files_${n} ${arg})
    endif()
  endforeach()
  set(set "")
  foreach(n IN LISTS SPH_LESSONS)
    set(target sph_functions${n})
    if(n IN_LIST changed)
      set(target sph_functions${n}_${tag})
      if(NOT TARGET ${target})
        add_library(${target} OBJECT ${files_${n}})
        sph_precompiled(${target})
        target_link_libraries(${target} PUBLIC sph_lesson${n}_headers sph_solver)
        target_compile_options(${target} PRIVATE -O1 -Wno-unused-parameter)
      endif()
    endif()
    list(APPEND set ${target})
  endforeach()
  set(${out} ${set} PARENT_SCOPE)
endfunction()

# sph_lesson(program n suffix functions...): lesson n's program
# (lessons/01_kernel/main.cpp -> build/bin/lesson01_kernel), its main
# compiled once per suffix (lesson01_kernelSUFFIX_main) against the course
# copy of that suffix, and linked with the functions given (one object
# library per lesson, in order): a lesson whose manifest says steps = false
# links its own functions and the earlier lessons', the solver and the
# plotter; every other lesson the course, the steps and every lesson's.
function(sph_lesson program n suffix)
  set(functions ${ARGN})
  set(main lesson${SPH_${n}_DIR}${suffix}_main)
  set(plain sph_plain_steps${suffix})
  set(alone FALSE)
  if(DEFINED SPH_${n}_steps AND NOT SPH_${n}_steps)
    set(alone TRUE)
    list(FIND SPH_LESSONS ${n} at)
    math(EXPR count "${at} + 1")
    list(SUBLIST functions 0 ${count} functions)
    set(plain "")
  endif()
  if(NOT TARGET ${main})
    add_library(${main} OBJECT ${CMAKE_SOURCE_DIR}/lessons/${SPH_${n}_DIR}/main.cpp)
    sph_precompiled(${main})
    if(alone)
      target_link_libraries(${main} PUBLIC sph_lesson_main sph_solver${suffix} sph_plot PRIVATE sph_lesson${n}_headers)
    else()
      target_link_libraries(${main} PUBLIC sph_lesson_main sph_course${suffix} PRIVATE sph_lesson${n}_headers)
    endif()
  endif()
  add_executable(${program})
  target_link_libraries(${program} PRIVATE ${main} ${plain} ${functions})
endfunction()
foreach(n IN LISTS SPH_LESSONS)
  sph_lesson(lesson${SPH_${n}_DIR} ${n} "" ${SPH_FUNCTIONS})
endforeach()

# sph_changed_copy(copy file from to times [from to times ...]): writes
# `copy`, the text of `file` (relative to the top folder) with each `from`
# replaced by its `to`; configuring fails unless each `from` occurs exactly
# `times` times, so that an edit of the file cannot silently switch a change
# off. (A ';' in a change is written @SEMI@: a CMake list would split it.)
function(sph_changed_copy copy file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${file})
  file(READ ${CMAKE_SOURCE_DIR}/${file} text)
  set(changes "${ARGN}")   # (quoted: a change to nothing is an element too)
  list(LENGTH changes count)
  math(EXPR last "${count} - 1")
  foreach(k RANGE 0 ${last} 3)
    list(SUBLIST changes ${k} 3 change)
    list(POP_FRONT change from to times)
    string(REPLACE "@SEMI@" ";" from "${from}")
    string(REPLACE "@SEMI@" ";" to "${to}")
    string(LENGTH "${text}" before)
    string(REPLACE "${from}" "" without "${text}")
    string(LENGTH "${without}" after)
    string(LENGTH "${from}" each)
    math(EXPR found "(${before} - ${after}) / ${each}")
    if(NOT found EQUAL times)
      message(FATAL_ERROR "${copy}: '${from}' occurs ${found} times in ${file}, expected ${times}")
    endif()
    string(REPLACE "${from}" "${to}" text "${text}")
  endforeach()
  file(WRITE ${copy}.new "${text}")
  file(COPY_FILE ${copy}.new ${copy} ONLY_IF_DIFFERENT)
endfunction()

# `cmake --build build --target figures` regenerates every figure in
# figures/: the lessons', and for each preset scene its final state and its
# space-time image; for the scenes whose motion the book shows, their
# animation (not all: an animation is a large file to commit).
set(SPH_ANIMATED_SCENES blast_waves leblanc)
add_custom_target(figures)
foreach(n IN LISTS SPH_LESSONS)
  add_custom_command(TARGET figures POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:lesson${SPH_${n}_DIR}> ${SPH_FIGURES_DIR}
    COMMENT "Regenerating the figures of lesson ${n}")
  add_dependencies(figures lesson${SPH_${n}_DIR})
endforeach()
file(GLOB scene_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.toml)
list(SORT scene_files)
foreach(scene_file IN LISTS scene_files)
  get_filename_component(scene ${scene_file} NAME_WE)
  set(run_dir ${CMAKE_BINARY_DIR}/scene-runs/${scene})
  # (A scene with no exact solution may have a converged run of our own to
  # draw against: scenes/reference/NAME_nN.csv.)
  file(GLOB reference CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/reference/${scene}_n*.csv)
  if(reference)
    set(reference --reference ${reference})
  endif()
  add_custom_command(TARGET figures POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${run_dir}
    COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:sph_command> run ${scene} --quiet
            --png ${SPH_FIGURES_DIR}/scene_${scene}.png --out ${run_dir} ${reference}
    COMMAND ${CMAKE_COMMAND} -E copy ${run_dir}/${scene}_spacetime.png ${SPH_FIGURES_DIR}/scene_${scene}_spacetime.png
    COMMENT "Running the ${scene} scene")
  if(scene IN_LIST SPH_ANIMATED_SCENES)
    add_custom_command(TARGET figures POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy ${run_dir}/${scene}_animation.png ${SPH_FIGURES_DIR}/scene_${scene}_animation.png)
  endif()
endforeach()
add_dependencies(figures sph_command)
