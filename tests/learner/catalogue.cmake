# The tests of the learner's track (label learner).
set(skeletons ${CMAKE_BINARY_DIR}/learner/lessons)   # (a path with lessons/ in it, as the learner's)
sph_write_skeletons(${skeletons} 01 TRUE)

# sph_learner_test(name regex command...): a ctest test, label learner,
# that passes when the output matches (a hang fails by its time limit).
# The program it runs is put in build/learner/bin/.
function(sph_learner_test name regex program)
  set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/learner/bin)
  add_test(NAME "learner: ${name}" COMMAND ${program} ${ARGN})
  set_tests_properties("learner: ${name}" PROPERTIES LABELS learner TIMEOUT 120 PASS_REGULAR_EXPRESSION "${regex}"
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endfunction()

foreach(number IN LISTS SPH_LEARNER_LESSONS)
  set(dir ${SPH_LESSON_DIR_${number}})
  # The reference, filled in, passes every lesson's checks.
  sph_learner_set(reference 99 reference ${skeletons})
  sph_learner_check(learner_check${number} ${number} ${reference})
  sph_learner_test("the reference passes lesson ${number}'s checks" "lesson ${number}: all [0-9]+ checks pass"
                   learner_check${number})
  # Started at this lesson, the skeletons untouched: its checks and its
  # program compile, and stop at its first function with its own line.
  sph_learner_set(started ${number} skeleton ${skeletons})
  sph_learner_check(learner_start${number}_check ${number} ${started})
  sph_lesson_program(learner_start${number}_lesson lesson${dir}_main ${started})
  sph_learner_test("started at lesson ${number}, its checks say what to write first"
                   "^lesson ${number}: [^\n]+, is not written yet \\(lessons/${dir}/yours/[a-z_]+\\.cpp:[0-9]+\\)\n"
                   learner_start${number}_check)
  sph_learner_test("started at lesson ${number}, its program says what to write first"
                   "lesson ${number}: [^\n]+, is not written yet \\(lessons/${dir}/yours/[a-z_]+\\.cpp:[0-9]+\\)"
                   learner_start${number}_lesson ${CMAKE_BINARY_DIR}/learner/figures/start${number})
endforeach()

# The mistake catalogue: each a copy of a lesson's own file with one
# mistake in it, linked in place of the lesson's functions; the lesson's
# checks must fail with the message named (a regular expression of their
# first line). The margin after each: how far the learner's code then lands
# from the check's tolerance, as `--margins` prints it, measured when the
# check was written (a mistake the check catches by its pattern, not by
# size, is caught whatever its size: "pattern").
#
# sph_learner_mistake(name number file message  from to times [from to times ...])
function(sph_learner_mistake name number file message)
  set(copy ${CMAKE_BINARY_DIR}/learner/mistakes/${name}/${file})
  sph_changed_copy(${copy} ${file} "${ARGN}")   # quoted: keeps a change to nothing ("")
  set(target sph_functions${number}_mistake_${name})
  sph_functions(${target} ${number} sph_solver ${copy})
  target_compile_options(${target} PRIVATE -O1 -Wno-unused-parameter)
  sph_learner_set(set 99 reference ${skeletons} ${number} ${target})
  sph_learner_check(learner_mistake_${name} ${number} ${set})
  sph_learner_test("mistake ${name}: lesson ${number}'s checks say what it is" "^lesson ${number}: ${message}"
                   learner_mistake_${name})
endfunction()

# The variants: lessons' files written otherwise but correctly
# (tests/learner/variants/NAME/FILE); the lesson's checks must pass them.
function(sph_learner_variant name number file)
  set(target sph_functions${number}_variant_${name})
  sph_functions(${target} ${number} sph_solver ${CMAKE_SOURCE_DIR}/tests/learner/variants/${name}/${file})
  target_compile_options(${target} PRIVATE -O1)
  sph_learner_set(set 99 reference ${skeletons} ${number} ${target})
  sph_learner_check(learner_variant_${name} ${number} ${set})
  sph_learner_test("variant ${name}: lesson ${number}'s checks pass it" "lesson ${number}: all [0-9]+ checks pass"
                   learner_variant_${name})
endfunction()

set(kernel lessons/01_kernel/kernel.cpp)
# The misprint: (2 - q^3) in the second branch. Pattern: W < 0 at q = 1.5
# (-0.458 against 0.0417 at h = 0.5).
sph_learner_mistake(kernel_misprint 01 ${kernel} "W\\(r, h\\) is negative at q = 1.5: eq. \\(10\\)'s second branch is \\(2 - q\\)\\^3 / 4"
  "0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q)" "0.25 * (2.0 - q * q * q)" 1)
# 1/h in front instead of 2/(3h). Margin 5e13: W(0, h) 2 against 1.333 at h = 0.5.
sph_learner_mistake(kernel_one_over_h 01 ${kernel} "W\\(0, h\\) is 1/h, not 2/\\(3h\\)"
  "return 2.0 / (3.0 * h) *" "return 1.0 / h *" 2)

set(density lessons/02_density/density.cpp)
# The particle's own term left out. Margin 5.5e11 (rho 0.618 against 1.387).
sph_learner_mistake(density_no_self 02 ${density} "the particle's own mass is missing from its density"
  "p.rho[i] = p.m[i] * W(0.0, p.h[i])" "p.rho[i] = 0.0" 1)
# Each pair added to its first particle only. Margin 2.1e11.
sph_learner_mistake(density_one_side 02 ${density} "each pair adds to one of its particles only"
  "if (p.is_real(j)) p.rho[j] += p.m[i] * W(x_ij, p.h[j])" "(void)0" 1)
# The neighbour's h in place of the particle's own. Margin 3.4e8 (rho off by
# 3.4e-4 of itself, at the particles whose neighbours' h differ).
sph_learner_mistake(density_h_j 02 ${density} "rho_i takes W\\(x_i - x_j, h_j\\)"
  "p.rho[i] += p.m[j] * W(x_ij, p.h[i])" "p.rho[i] += p.m[j] * W(x_ij, p.h[j])" 1
  "p.rho[j] += p.m[i] * W(x_ij, p.h[j])" "p.rho[j] += p.m[i] * W(x_ij, p.h[i])" 1)

set(pressure lessons/03_pressure/pressure.cpp)
# A sign slip in (8): a_i pushed towards j. Margin 2.0e13 (a_i 289.2 against -289.0).
sph_learner_mistake(pair_force_sign 03 ${pressure} "a_i has the wrong sign: eq. \\(8\\) pushes the two apart"
  "p.a[i] -= p.m[j] * F_ij" "p.a[i] += p.m[j] * F_ij" 1)
# The 1/2 of (12) missing. Margin 1.0e13 (twice the heating).
sph_learner_mistake(heating_no_half 03 ${pressure} "the pair's heating is twice eq. \\(12\\)'s: the 1/2 in front of its sum is missing"
  "p.m[j] * 0.5 * F_ij * v_ij" "p.m[j] * F_ij * v_ij" 1 "p.m[i] * 0.5 * F_ij * v_ij" "p.m[i] * F_ij * v_ij" 1)
# The sound speed without gamma. Margin 1.5e14 (c_s off by 1 - 1/sqrt(1.4)).
sph_learner_mistake(sound_speed_no_gamma 03 ${pressure} "sound_speed leaves gamma out"
  "std::sqrt(gamma * P / rho)" "std::sqrt(P / rho)" 1)
# Eq. (5) as the source prints it, (gamma - 1) rho eps as its first term.
# Margin 1.7e14 (c_s 2.309 against 1.826 at gamma = 5/3, rho = 2, P = 4).
sph_learner_mistake(sound_speed_misprint 03 ${pressure} "sound_speed follows eq. \\(5\\) as printed: its first term, \\(gamma - 1\\) rho eps, is a misprint"
  "std::sqrt(gamma * P / rho)" "std::sqrt(P + (gamma - 1.0) * P / rho)" 1)
# Symplectic Euler drifting with the old velocity. Pattern: x off by dt^2 a.
sph_learner_mistake(euler_old_velocity 03 ${pressure} "x moves with the old velocity"
  "p.v[i] += dt * p.a[i]@SEMI@\n        p.x[i] += dt * p.v[i]@SEMI@" "p.x[i] += dt * p.v[i]@SEMI@\n        p.v[i] += dt * p.a[i]@SEMI@" 1)

set(viscosity lessons/04_viscosity/viscosity.cpp)
# Pi_ij acting on receding pairs too. Pattern: -0.0333 where it must be 0.
sph_learner_mistake(viscosity_receding 04 ${viscosity} "Pi_ij acts on a pair that recedes"
  "if (!(v_ij * x_ij < 0.0)) return 0.0@SEMI@" "" 1)

set(leapfrog lessons/05_leapfrog/leapfrog.cpp)
# The viscosity evaluated with v^(n-1/2) instead of eq. (9)'s v^n. Pattern: v_n
# is v^{n-1/2} exactly (0.5 against 0.502); a whole run cannot tell.
sph_learner_mistake(viscosity_old_velocity 05 ${leapfrog} "the forces get v\\^\\{n-1/2\\}"
  "sums.forces(p, v_n)@SEMI@                      // a^n" "sums.forces(p, p.v)@SEMI@                      // a^n" 1)
# The step from the largest bound (the smallest sound speed): CFL 0.295 in
# effect on the worksheet, and stable, so only the one-step check sees it.
# Margin 5e14 (dt 0.005 against 0.00333).
sph_learner_mistake(time_step_largest_bound 05 ${leapfrog} "the time step is the largest of the particles' bounds"
  "double dt = dt_old@SEMI@" "double dt = 0.0@SEMI@" 1 "dt = std::min(dt, cfl" "dt = std::max(dt, cfl" 1
  "return dt@SEMI@" "return std::min(dt, dt_old)@SEMI@" 1)
# The step that forgets dt_old. Margin 2.3e15 (dt 0.00333 against dt_old 0.001).
sph_learner_mistake(time_step_grows 05 ${leapfrog} "the time step is longer than the step before"
  "double dt = dt_old@SEMI@" "double dt = 1e300@SEMI@" 1)
# eps advanced with the rate after the step (first order, like (11): a run
# cannot tell). Pattern: eps + dt deps(x^{n+1}) exactly.
sph_learner_mistake(eps_rate_after 05 ${leapfrog} "eps is advanced with the rate after the step"
  "p.eps[i] += dt * p.deps[i]@SEMI@  // (11)" "" 1
  "sums.density(p)@SEMI@   // rho^{n+1}, P, c_s"
  "sums.forces(p, p.v)@SEMI@ for (Index i = p.first@SEMI@ i < p.last@SEMI@ ++i) p.eps[i] += dt * p.deps[i]@SEMI@ sums.density(p)@SEMI@" 1)
# eps by the trapezoid (lesson 10's), not eq. (11) as printed. Pattern: eps +
# dt/2 (deps(x^n) + deps(x^{n+1})) exactly.
sph_learner_mistake(eps_trapezoid 05 ${leapfrog} "eps is advanced by the mean of the step's two rates, the trapezoid of lesson 10"
  "p.eps[i] += dt * p.deps[i]@SEMI@  // (11)" "p.eps[i] += 0.5 * dt * p.deps[i]@SEMI@" 1
  "sums.density(p)@SEMI@   // rho^{n+1}, P, c_s"
  "sums.forces(p, p.v)@SEMI@ for (Index i = p.first@SEMI@ i < p.last@SEMI@ ++i) p.eps[i] += 0.5 * dt * p.deps[i]@SEMI@ sums.density(p)@SEMI@" 1)

# At least two correct versions of each lesson's functions, written otherwise.
# The margin after each: the nearest any of its checks came to failing (as
# `--margins` prints it; under 1 passes). Where it is the same for both
# versions it is the physics', not the version's: lesson 04's energy drift
# (1.06e-3 against 1.5e-3) and lesson 05's momentum (4.7e-14 against 1e-13).
# kernel_*: 0.15 (continuity at q = 1); density_*: 0.0047 (the worksheet's
# plateaus); pressure_*: 0.22 (eq. (6), one rounding); viscosity_*: 0.71;
# leapfrog_*: 0.47.
sph_learner_variant(kernel_branch_free 01 kernel.cpp)
sph_learner_variant(kernel_expanded 01 kernel.cpp)
sph_learner_variant(density_all_pairs 02 density.cpp)
sph_learner_variant(density_reversed 02 density.cpp)
sph_learner_variant(pressure_mirrored 03 pressure.cpp)
sph_learner_variant(pressure_split 03 pressure.cpp)
sph_learner_variant(viscosity_one_division 04 viscosity.cpp)
sph_learner_variant(viscosity_mu_first 04 viscosity.cpp)
sph_learner_variant(leapfrog_loops 05 leapfrog.cpp)
sph_learner_variant(leapfrog_arrays 05 leapfrog.cpp)
