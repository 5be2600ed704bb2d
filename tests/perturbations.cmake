# Checks that can fail, shown failing: the lessons and their tests built once
# more against a solver with one number changed, and ctest tests that pass
# only when the chosen checks then fail (label "perturbed"; CI runs them with
# the rest).
#
# A perturbation is a copy of one solver header with one piece of text
# replaced, put in an include folder that the perturbed targets search before
# src/. Configuring fails if the text is not found exactly as often as
# expected, so an edit of the header cannot silently switch a perturbation
# off.

function(sph_perturbation name header from to times)
  set(original ${CMAKE_SOURCE_DIR}/src/sph/${header})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${original})
  file(READ ${original} text)
  string(REPLACE "${from}" "${to}" changed "${text}")
  # How often `from` occurs: the length it removes, over its length.
  string(LENGTH "${text}" before)
  string(REPLACE "${from}" "" without "${text}")
  string(LENGTH "${without}" after)
  string(LENGTH "${from}" each)
  math(EXPR found "(${before} - ${after}) / ${each}")
  if(NOT found EQUAL times)
    message(FATAL_ERROR "perturbation ${name}: '${from}' occurs ${found} times in src/sph/${header}, expected ${times}")
  endif()
  set(root ${CMAKE_BINARY_DIR}/perturbed/${name})
  file(MAKE_DIRECTORY ${root}/sph)
  file(WRITE ${root}/sph/${header}.new "${changed}")
  file(COPY_FILE ${root}/sph/${header}.new ${root}/sph/${header} ONLY_IF_DIFFERENT)

  sph_solver_library(sph_solver_${name})
  target_include_directories(sph_solver_${name} BEFORE PUBLIC ${root})
  sph_course_library(sph_course_${name} sph_solver_${name})
  sph_plain_steps(sph_plain_steps_${name} sph_solver_${name})
  set(targets sph_solver_${name} sph_course_${name} sph_plain_steps_${name})
  set(functions "")
  foreach(number IN LISTS SPH_LESSON_NUMBERS)
    sph_functions(sph_functions${number}_${name} ${number} sph_solver_${name} ${SPH_LESSON_SOURCES_${number}})
    list(APPEND functions sph_functions${number}_${name})
  endforeach()
  list(APPEND targets ${functions})
  foreach(dir IN LISTS SPH_LESSON_DIRS)
    sph_lesson(lesson${dir}_${name} ${dir} sph_solver_${name} sph_course_${name} sph_plain_steps_${name} ${functions})
    string(SUBSTRING ${dir} 0 2 number)
    sph_lesson_test(test_lesson${number}_${name} test_${dir}.cpp sph_course_${name} sph_plain_steps_${name}
                    lesson${dir}_${name} ${functions})
    list(APPEND targets lesson${dir}_${name} test_lesson${number}_${name})
  endforeach()
  # Built for what they show, not for speed: -O1 compiles in half the time,
  # and the perturbation outweighs any round-off it changes.
  foreach(target IN LISTS targets)
    target_compile_options(${target} PRIVATE -O1)
  endforeach()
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

# The M4 kernel 1e-3 too large (W and its gradient).
sph_perturbation(kernel kernel.hpp "return 2.0 / 3.0 *" "return 1.001 * 2.0 / 3.0 *" 2)
# The linear viscosity term 10 % too strong, in the pair loops' Pi_ij (as if alpha were 1.1).
sph_perturbation(viscosity viscosity.hpp "(-visc.alpha * c_ij * d" "(-1.1 * visc.alpha * c_ij * d" 1)

# What each perturbation breaks: in every lesson at least one check of its
# numbers and its figure check (the kernel), and in every lesson with
# viscosity its numbers (the viscosity; lesson 09's figure, two runs at h/dx
# 1 and 3, moves too little). The lessons' other checks (the Riemann solver,
# the neighbour search, breakdown diagnoses, ...) do not involve what is
# changed, and pass.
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

sph_must_fail(viscosity 03 number "(8), (12) every fast force path equals the reference loop, for every combination of the model's switches")
sph_must_fail(viscosity 04 number "Pi_ij with one division (the pair loops') is Pi_ij as written")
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
