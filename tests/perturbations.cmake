# Checks that can fail, shown failing: the lessons and their tests built once
# more against a solver with one number changed, and ctest tests that pass
# only when the chosen checks then fail (label "perturbed"; CI runs them with
# the rest).
#
# A perturbation changes one number in the function a lesson runs (its own,
# lessons/NN_topic/*.cpp) and the same number in the solver's fast path
# (src/sph/*.hpp), so that the plain form and the fast one stay equal and
# what the lessons print and draw moves. Each change is one piece of text
# replaced in a copy of the file: a lesson's .cpp is compiled from its copy,
# a solver header's copy is put in an include folder that the perturbed
# targets search before src/ (sph_changed_copy, CMakeLists.txt: configuring
# fails if the text is not found exactly as often as expected).

# sph_perturbed_copy(name file from to times): the changed copy of `file`
# under build/perturbed/name/.
function(sph_perturbed_copy name file from to times)
  sph_changed_copy(${CMAKE_BINARY_DIR}/perturbed/${name}/${file} ${file} "${from}" "${to}" ${times})
endfunction()

# What a change reaches. Of a perturbed copy's files, those that include no
# changed header (directly or through others) compile to the same object as
# the main build's, but for its -O1 (below): they are linked from there
# instead of compiled again. Which files a file includes is read at configure
# time from its #include "..." lines, resolved as the compiler does here
# (the file's own folder, src/, the top folder); every file read is a
# configure dependency, so that a file which comes to include a changed
# header is compiled again.
#
# sph_included_files(file out): `file` and every project file it includes,
# directly or not; "?" among them where an include was not found here (then
# the file counts as reached by any change).
function(sph_included_files file out)
  string(MAKE_C_IDENTIFIER "${file}" key)
  get_property(known GLOBAL PROPERTY SPH_INCLUDED_${key} SET)
  if(known)
    get_property(files GLOBAL PROPERTY SPH_INCLUDED_${key})
    set(${out} ${files} PARENT_SCOPE)
    return()
  endif()
  set_property(GLOBAL PROPERTY SPH_INCLUDED_${key} ${file})   # (ends a cycle; #pragma once files have none)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  get_filename_component(here ${file} DIRECTORY)
  set(files ${file})
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" name "${line}")
    set(found "")
    foreach(root ${here} ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
      if(EXISTS ${root}/${name})
        get_filename_component(found ${root}/${name} ABSOLUTE)
        break()
      endif()
    endforeach()
    if(found)
      sph_included_files(${found} included)
      list(APPEND files ${included})
    else()
      list(APPEND files "?")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES files)
  set_property(GLOBAL PROPERTY SPH_INCLUDED_${key} ${files})
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# sph_reuse_unreached(target main headers...): of `target`'s sources that
# `main` (its counterpart in the main build) compiles too, those that reach
# none of `headers` (absolute paths; with the precompiled header, which every
# file reads) are taken out and the main build's objects linked in their
# place. An object library's objects go to whoever links it, as its own
# would; one left with nothing to compile keeps an empty file.
function(sph_reuse_unreached target main)
  set(headers ${ARGN})
  get_target_property(sources ${target} SOURCES)
  get_target_property(main_sources ${main} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(main_dir ${main} SOURCE_DIR)
  list(TRANSFORM main_sources PREPEND ${main_dir}/ REGEX "^[^/]")
  sph_included_files(${CMAKE_SOURCE_DIR}/src/sph/precompiled.hpp everyone)
  set(kept "")
  set(names "")
  foreach(source IN LISTS sources)
    set(path ${source})
    if(NOT IS_ABSOLUTE ${path})
      set(path ${dir}/${path})
    endif()
    set(reached TRUE)
    if(path IN_LIST main_sources)
      sph_included_files(${path} files)
      list(APPEND files ${everyone})
      set(reached FALSE)
      foreach(file IN LISTS headers ITEMS "?")
        if(file IN_LIST files)
          set(reached TRUE)
        endif()
      endforeach()
    endif()
    if(reached)
      list(APPEND kept ${source})
    else()
      get_filename_component(name ${path} NAME)
      string(REGEX REPLACE "([.+])" "\\\\\\1" name "${name}")
      list(APPEND names ${name})
    endif()
  endforeach()
  if(NOT names)
    return()
  endif()
  # (An object's path ends in its source's name and ".o"; one target's
  # sources have different names, which the check below holds to.)
  set(main_names ${main_sources})
  list(TRANSFORM main_names REPLACE ".*/" "")
  set(unique ${main_names})
  list(REMOVE_DUPLICATES unique)
  if(NOT unique STREQUAL main_names)
    message(FATAL_ERROR "sph_reuse_unreached: two sources of ${main} have one name: ${main_names}")
  endif()
  list(JOIN names "|" alternatives)
  message(VERBOSE "${target}: the main build's objects of ${alternatives}")
  set(objects "$<FILTER:$<TARGET_OBJECTS:${main}>,INCLUDE,/(${alternatives})\\.o$>")
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "OBJECT_LIBRARY")
    if(NOT kept)
      set(kept ${CMAKE_BINARY_DIR}/perturbed/nothing.cpp)
      file(CONFIGURE OUTPUT ${kept} CONTENT "// A perturbed copy with nothing of its own to compile (tests/perturbations.cmake).\n")
      set_source_files_properties(${kept} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
    set_property(TARGET ${target} PROPERTY SOURCES ${kept})
    target_sources(${target} INTERFACE ${objects})
  else()
    set_property(TARGET ${target} PROPERTY SOURCES ${kept} ${objects})
  endif()
  add_dependencies(${target} ${main})
endfunction()

# sph_perturbation(name lessons  file from to times  [file from to times ...]):
# the lessons numbered in `lessons` (a list: "04;05") and their tests, built
# against the changed files (only those whose checks are asked to fail below).
function(sph_perturbation name lessons)
  set(changes ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/perturbed/${name}/src)   # holds sph/HEADER for a changed solver header
  file(MAKE_DIRECTORY ${root}/sph)
  set(changed_sources "")
  set(changed_headers "")
  list(LENGTH changes n)
  math(EXPR last "${n} - 1")
  foreach(k RANGE 0 ${last} 4)
    list(SUBLIST changes ${k} 4 change)
    list(GET change 0 file)
    list(GET change 1 from)
    list(GET change 2 to)
    list(GET change 3 times)
    sph_perturbed_copy(${name} ${file} "${from}" "${to}" ${times})
    if(file MATCHES "^lessons/.*\\.cpp$")
      list(APPEND changed_sources ${file})
    elseif(file MATCHES "^src/sph/.*\\.hpp$")
      list(APPEND changed_headers ${file})
    else()
      message(FATAL_ERROR "perturbation ${name}: ${file} is neither a lesson's .cpp nor a solver header")
    endif()
  endforeach()

  sph_solver_library(sph_solver_${name})
  target_include_directories(sph_solver_${name} BEFORE PUBLIC ${root})
  sph_course_library(sph_course_${name} sph_solver_${name})
  sph_plain_steps(sph_plain_steps_${name} sph_solver_${name})
  set(targets sph_solver_${name} sph_course_${name} sph_plain_steps_${name})
  set(functions "")
  foreach(number IN LISTS SPH_LESSON_NUMBERS)
    set(sources "")
    foreach(source IN LISTS SPH_LESSON_SOURCES_${number})
      file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${source})
      if(relative IN_LIST changed_sources)
        list(APPEND sources ${CMAKE_BINARY_DIR}/perturbed/${name}/${relative})
      else()
        list(APPEND sources ${source})
      endif()
    endforeach()
    sph_functions(sph_functions${number}_${name} ${number} sph_solver_${name} ${sources})
    list(APPEND functions sph_functions${number}_${name})
  endforeach()
  list(APPEND targets ${functions})
  foreach(number IN LISTS lessons)
    set(dir ${SPH_LESSON_DIR_${number}})
    sph_lesson(lesson${dir}_${name} ${dir} sph_solver_${name} sph_course_${name} sph_plain_steps_${name} ${functions})
    sph_lesson_test(test_lesson${number}_${name} test_${dir}.cpp sph_course_${name} sph_plain_steps_${name}
                    lesson${dir}_${name} ${functions})
    list(APPEND targets lesson${dir}_${name}_main test_lesson${number}_${name})
  endforeach()
  # Built for what they show, not for speed: -O1 compiles in half the time,
  # and the perturbation outweighs any round-off it changes.
  foreach(target IN LISTS targets)
    target_compile_options(${target} PRIVATE -O1)
  endforeach()
  # What the changed headers do not reach is the main build's.
  set(headers "")
  foreach(file IN LISTS changed_headers)
    list(APPEND headers ${CMAKE_SOURCE_DIR}/${file})
  endforeach()
  foreach(target IN LISTS targets)
    if(target MATCHES "^(test_lesson[0-9]+)_${name}$")
      set(main ${CMAKE_MATCH_1})   # (the program it checks comes in a file of its own)
    elseif(target MATCHES "^(.*)_${name}_main$")
      set(main ${CMAKE_MATCH_1}_main)
    else()
      string(REGEX REPLACE "_${name}$" "" main ${target})
    endif()
    sph_reuse_unreached(${target} ${main} ${headers})
  endforeach()
endfunction()

# sph_wrong_function(name number file from to times figure_case): lesson
# `number`'s program linked with one of its own functions changed (a copy of
# `file`, one of its lessons/NN_topic/*.cpp, with `from` replaced by `to`),
# every other function as it is; its figure check, run on that program
# (tests/figure_check.hpp, SPH_LESSON_UNDER_TEST), must fail: what the
# lesson's function computes is what its figures show. One object file and
# one program each.
function(sph_wrong_function name number file from to times figure_case)
  sph_perturbed_copy(${name} ${file} "${from}" "${to}" ${times})
  set(functions "")
  foreach(n IN LISTS SPH_LESSON_NUMBERS)
    if(n STREQUAL number)
      set(sources "")
      foreach(source IN LISTS SPH_LESSON_SOURCES_${n})
        file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${source})
        if(relative STREQUAL file)
          list(APPEND sources ${CMAKE_BINARY_DIR}/perturbed/${name}/${relative})
        else()
          list(APPEND sources ${source})
        endif()
      endforeach()
      sph_functions(sph_functions${n}_${name} ${n} sph_solver ${sources})
      target_compile_options(sph_functions${n}_${name} PRIVATE -O1)
      list(APPEND functions sph_functions${n}_${name})
    else()
      list(APPEND functions sph_functions${n})
    endif()
  endforeach()
  set(dir ${SPH_LESSON_DIR_${number}})
  sph_lesson_program(lesson${dir}_${name} lesson${dir}_main ${functions})
  string(REPLACE "," "\\," filter "${figure_case}")
  set(test "perturbed ${name}: lesson${number}: ${figure_case}")
  add_test(NAME "${test}" COMMAND test_lesson${number} "--test-case=${filter}")
  set_tests_properties("${test}" PROPERTIES LABELS perturbed PASS_REGULAR_EXPRESSION "; diff image: /"
    ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;SPH_LESSON_UNDER_TEST=$<TARGET_FILE:lesson${dir}_${name}>")
endfunction()

# sph_must_fail(name number kind case): the test case of lesson `number`, run
# against perturbation `name`, must fail: a number check ("is NOT correct!" in
# doctest's report, not a crash) or the figure check (its report of the
# differing pixels and the diff image it wrote).
function(sph_must_fail name number kind case)
  if(kind STREQUAL "figure")
    set(expect "; diff image: /")
  else()
    set(expect "is NOT correct!")
  endif()
  string(REPLACE "," "\\," filter "${case}")   # doctest's filters split at commas
  add_test(NAME "perturbed ${name}: lesson${number}: ${case}"
           COMMAND test_lesson${number}_${name} "--test-case=${filter}")
  set_tests_properties("perturbed ${name}: lesson${number}: ${case}" PROPERTIES
    LABELS perturbed ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" PASS_REGULAR_EXPRESSION "${expect}")
endfunction()

# The M4 kernel 1e-3 too large (W and its gradient), as the lessons run it
# and in the solver's pair loops.
sph_perturbation(kernel "${SPH_LESSON_NUMBERS}"
  lessons/01_kernel/kernel.cpp "return 2.0 / (3.0 * h" "return 1.001 * 2.0 / (3.0 * h" 4
  src/sph/kernel.hpp "return 2.0 / 3.0 *" "return 1.001 * 2.0 / 3.0 *" 2)
# The linear viscosity term 10 % too strong (as if alpha were 1.1), in the
# lessons' Pi_ij and in the pair loops'.
sph_perturbation(viscosity "04;05;06;07;08;09"
  lessons/04_viscosity/viscosity.cpp "(-visc.alpha * c_ij * mu_ij" "(-1.1 * visc.alpha * c_ij * mu_ij" 1
  src/sph/viscosity.hpp "(-visc.alpha * c_ij * d" "(-1.1 * visc.alpha * c_ij * d" 1)

# What each perturbation breaks: in every lesson at least one check of its
# numbers and its figure check (the kernel), and in every lesson with
# viscosity its numbers (the viscosity; lesson 09's figure, two runs at h/dx
# 1 and 3, moves too little). The lessons' other checks (the Riemann solver,
# the neighbour search, breakdown diagnoses, ...) do not involve what is
# changed, and pass; so do the checks that hold the fast path to the
# lessons' functions, both being changed alike.
set(figure_case "figures match the committed expected figures")
foreach(number 01 02 03 04 05)
  sph_must_fail(kernel ${number} figure "${figure_case}")
endforeach()
foreach(number 06 07 08 09 10)
  sph_must_fail(kernel ${number} figure "lesson ${number}'s figure matches the expected one")
endforeach()
sph_must_fail(kernel 01 number "(10) W integrates to one")
sph_must_fail(kernel 01 number "(10) W is non-negative, even, continuous, and zero from 2h on")
sph_must_fail(kernel 01 number "uniform lattice sum for h/dx = 1.2, 1.5, 2")
sph_must_fail(kernel 02 number "(1) the worksheet state: 1 and 0.25 away from the jump")
sph_must_fail(kernel 02 number "boundary particles keep the end densities within 0.5 % of ambient")
sph_must_fail(kernel 02 number "summation density conserves mass: the interpolant integrates to sum m")
sph_must_fail(kernel 03 number "(8) a uniform state has zero interior acceleration")
sph_must_fail(kernel 03 number "without viscosity the run stops cleanly and says why")
sph_must_fail(kernel 04 number "the numbers the book quotes: L1 = 7.00e-3 at t = 0.2, energy drift 1.06e-3")
sph_must_fail(kernel 05 number "L1 density error on [-0.4, 0.4] at each figure time")
sph_must_fail(kernel 05 number "momentum: the boundary's push (P_L - P_R) t, to round-off")
sph_must_fail(kernel 06 number "the book's table: L1 at t = 0.2 for N = 250 ... 2000, fixed h and grad-h")
sph_must_fail(kernel 07 number "the pressure blip at the contact: 4.8 % without, 0.50 % with (N = 1000), and L1 hardly moves")
sph_must_fail(kernel 08 number "in the run, alpha_i is high at the shock and alpha_min on the plateaus, and the error falls")
sph_must_fail(kernel 09 number "lattice bias: M4 exact at whole h/dx, Wendland C2 biased high and falling with h/dx")
sph_must_fail(kernel 09 number "runs with Wendland C2 at h = 3 m/rho and M4 at h = m/rho: the errors the book quotes")
sph_must_fail(kernel 10 number "the runs the book quotes: the worksheet at N = 1000, first and second order, and the strong shock")

sph_must_fail(viscosity 04 number "Pi_ij is zero for receding pairs and positive for approaching ones")
sph_must_fail(viscosity 04 number "the numbers the book quotes: L1 = 7.00e-3 at t = 0.2, energy drift 1.06e-3")
sph_must_fail(viscosity 05 number "L1 density error on [-0.4, 0.4] at each figure time")
sph_must_fail(viscosity 06 number "the book's table: L1 at t = 0.2 for N = 250 ... 2000, fixed h and grad-h")
sph_must_fail(viscosity 07 number "the pressure blip at the contact: 4.8 % without, 0.50 % with (N = 1000), and L1 hardly moves")
sph_must_fail(viscosity 08 number "in the run, alpha_i is high at the shock and alpha_min on the plateaus, and the error falls")
sph_must_fail(viscosity 09 number "runs with Wendland C2 at h = 3 m/rho and M4 at h = m/rho: the errors the book quotes")
sph_must_fail(viscosity 04 figure "${figure_case}")
sph_must_fail(viscosity 05 figure "${figure_case}")
# (Lesson 10's Godunov SPH has no viscosity; the SPH runs its figure shows
# beside it move too little for the figure check, as lesson 09's do.)
foreach(number 06 07 08)
  sph_must_fail(viscosity ${number} figure "lesson ${number}'s figure matches the expected one")
endforeach()

# Each lesson's own function, made wrong by one number, changes what that
# lesson draws (lesson 01's kernel and lesson 04's Pi_ij: the perturbations
# above).
sph_wrong_function(density_sum 02 lessons/02_density/density.cpp
  "p.rho[i] += p.m[j] * W(x_ij, p.h[i])" "p.rho[i] += 1.01 * p.m[j] * W(x_ij, p.h[i])" 1 "${figure_case}")
sph_wrong_function(pair_force 03 lessons/03_pressure/pressure.cpp
  "const double F_ij = (" "const double F_ij = 1.1 * (" 1 "${figure_case}")
sph_wrong_function(leapfrog_step 05 lessons/05_leapfrog/leapfrog.cpp
  "cfl * p.h[i] / p.c_s[i]" "1.1 * cfl * p.h[i] / p.c_s[i]" 1 "${figure_case}")
sph_wrong_function(grad_h_force 06 lessons/06_adaptive_h/smoothing_length.cpp
  "const double A_i = p.P[i] /" "const double A_i = 1.01 * p.P[i] /" 1 "lesson 06's figure matches the expected one")
sph_wrong_function(conduction 07 lessons/07_conductivity/conductivity.cpp
  "const double C_ij = alpha_u *" "const double C_ij = 2.0 * alpha_u *" 1 "lesson 07's figure matches the expected one")
sph_wrong_function(switch_decay 08 lessons/08_viscosity_switch/viscosity_switch.cpp
  "const double inv_tau = sigma *" "const double inv_tau = 2.0 * sigma *" 1 "lesson 08's figure matches the expected one")
sph_wrong_function(wendland 09 lessons/09_wendland/wendland.cpp
  "return 5.0 / (8.0 * h)" "return 1.01 * 5.0 / (8.0 * h)" 1 "lesson 09's figure matches the expected one")
sph_wrong_function(godunov_pair 10 lessons/10_godunov/godunov.cpp
  "const double F_ij = star.p * G_ij" "const double F_ij = 1.01 * star.p * G_ij" 1 "lesson 10's figure matches the expected one")

# Lesson 11: its summed pressure 1 % high (each neighbour's share of it),
# and the check that any correct pressure-energy SPH passes, a contact in
# pressure balance kept level, must catch it: h from the pressure then
# settles where P = 1.01 times the true sum, and P is no longer the
# balance's.
sph_perturbation(pressure_sum "11"
  lessons/11_pressure_energy/pressure_energy.cpp "s.P += x_j * w;" "s.P += 1.01 * x_j * w;" 1)
sph_must_fail(pressure_sum 11 number
  "a contact in pressure balance on the 4:1 lattice stays level with the summed pressure, not with rho eps")
