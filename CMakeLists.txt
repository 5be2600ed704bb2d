cmake_minimum_required(VERSION 3.25)
project(sph_shock_tube VERSION 0.1 LANGUAGES CXX)

# A course in smoothed particle hydrodynamics: one library (src/), one small
# executable per lesson (lessons/NN_topic/), one doctest suite per lesson
# (tests/test_NN_topic.cpp, ctest label lessonNN).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra)
# sqrt and friends need not set errno (nothing here reads it): without this
# GCC cannot vectorise a loop that takes a square root. Results are unchanged.
add_compile_options(-fno-math-errno)
# The pair loops are short (a block of 64 pairs is 8 vectors of AVX-512):
# unrolled, they spend less on loop control (about 3 % of a step at N = 1e5).
add_compile_options(-funroll-loops)
# The pair loops vectorise; with the machine's own vector width (AVX2, AVX-512)
# they run about twice as fast as with the x86-64 baseline (SSE2). The course
# is built where it runs, so this is on; turn it off for a binary that must
# run on other machines. (Where the CPU has fused multiply-adds, GCC uses them
# for a * b + c also in ISO C++ mode, and Eigen does in its vector code: a
# native build and a baseline build differ in the last bits, which the tests'
# tolerances allow for.)
# (With GCC 12.2 and AVX-512, src/sph/particles.hpp silences a false warning
# from GCC's own intrinsics header; see the comment there.)
option(SPH_NATIVE "Compile for this machine's CPU (-march=native)" ON)
if(SPH_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The build links about 80 programs (the lessons, their perturbed copies, the
# tests). GNU gold, which comes with binutils beside GCC's default ld.bfd,
# links them in about half the CPU time: relinking all 79 took 69 CPU-s with
# ld.bfd, 37 with gold (and 42 with LLVM's lld, a package more). The programs
# compute the same; SPH_GOLD=OFF links with the default.
option(SPH_GOLD "Link with GNU gold where the toolchain has it" ON)
if(SPH_GOLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold SPH_HAS_GOLD)
  if(SPH_HAS_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

# Every dependency is a Debian 12 package (see README.md).
find_package(PkgConfig REQUIRED)
# The figures' OpenGL context (src/plot/gl_context.hpp): OSMesa where it is
# installed (Mesa until 25.0), else EGL with no window system. With OSMesa,
# only OSMesa: libGL (OpenGL::GL) beside it would take over the gl* symbols.
set(SPH_RENDER_BACKEND auto CACHE STRING "The figures' OpenGL context: auto (OSMesa if installed, else EGL), osmesa or egl")
set_property(CACHE SPH_RENDER_BACKEND PROPERTY STRINGS auto osmesa egl)
if(NOT SPH_RENDER_BACKEND MATCHES "^(auto|osmesa|egl)$")
  message(FATAL_ERROR "SPH_RENDER_BACKEND=${SPH_RENDER_BACKEND}: expected auto, osmesa or egl")
endif()
set(SPH_RENDERER ${SPH_RENDER_BACKEND})
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)
if(SPH_RENDERER STREQUAL "auto")
  if(OSMESA_FOUND)
    set(SPH_RENDERER osmesa)
  else()
    set(SPH_RENDERER egl)
  endif()
endif()
if(SPH_RENDERER STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  message(STATUS "Figures: drawn by OSMesa ${OSMESA_VERSION} (SPH_RENDER_BACKEND=${SPH_RENDER_BACKEND})")
else()
  find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
  message(STATUS "Figures: drawn by EGL with no window system (SPH_RENDER_BACKEND=${SPH_RENDER_BACKEND})")
endif()
# The other back end, where it is installed too: the tests draw the lessons'
# figures and the renderer's with it as well (label other_backend), from
# the same objects linked with the other context (see sph_gl below).
set(SPH_OTHER_RENDERER "")
if(SPH_RENDERER STREQUAL "osmesa" AND OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND)
  set(SPH_OTHER_RENDERER egl)
elseif(SPH_RENDERER STREQUAL "egl" AND OSMESA_FOUND)
  set(SPH_OTHER_RENDERER osmesa)
endif()
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)   # its crc32, for the chunks of animated PNGs (libpng depends on zlib already)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Freetype REQUIRED)
find_package(OpenMP REQUIRED)   # GCC's libgomp: the optional threads of a step (its pair loops and its passes over the particles)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_file(SPH_FONT_REGULAR DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED NO_DEFAULT_PATH)
find_file(SPH_FONT_BOLD DejaVuSans-Bold.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED NO_DEFAULT_PATH)

# The layers, each a library in its own folder under src/, each lower one
# knowing nothing of those above it:
#
#   sph_solver  src/sph/     kernels, particles, neighbours, density, forces,
#                            integrators, the exact Riemann solver (no plotting, no TOML)
#   sph_io      src/io/      files written atomically, CSV
#   sph_scene   src/scene/   TOML scenes: parsed, checked, and run (solver, io, toml++)
#   sph_plot    src/plot/    figures to PNG and animated PNG: OSMesa, FreeType, libpng, zlib (io only)
#   sph_course  src/course/  what the lessons' mains share (solver, plot, io), and
#                            sph_lesson_main, the frame of every lesson's main (nothing)
#
# A layer's headers can be included only by code that links it: each target's
# include root is a folder of its own in the build tree holding one link, to
# its source folder. So `#include "sph/forces.hpp"` in src/plot/ does not
# compile, and the configure step refuses includes that climb out of a folder
# ("../") to get round that. It reads the course's own files only: in
# lessons/, each lesson folder's own files, never a folder inside one (the
# learner's lessons/NN_topic/yours/ and the backups ./learn keeps of them
# are theirs, and may hold anything).
set(SPH_INCLUDE_ROOTS ${CMAKE_BINARY_DIR}/include)
function(sph_layer target folder)
  set(root ${SPH_INCLUDE_ROOTS}/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${folder} ${root}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()
file(GLOB_RECURSE sph_all_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.hpp ${CMAKE_SOURCE_DIR}/src/*.cpp
     ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp)
file(GLOB sph_lesson_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*/*.cpp ${CMAKE_SOURCE_DIR}/lessons/*/*.hpp)
list(APPEND sph_all_sources ${sph_lesson_sources})
foreach(source IN LISTS sph_all_sources)
  file(STRINGS ${source} climbing REGEX "^#include \"\\.\\./")
  if(climbing)
    message(FATAL_ERROR "${source}: an include climbs out of its folder (${climbing}); include a layer's header by its layer name")
  endif()
endforeach()

# The committed expected figures, figures/, are written only on purpose: by
# the `figures` target (README command (1)), and by `sph bench --out figures`.
# Unless told otherwise the lessons write theirs into build/figures/ and
# `sph bench` its report into build/bench/, so that an exercise never
# overwrites what the figure tests compare against.
set(SPH_FIGURES_DIR ${CMAKE_SOURCE_DIR}/figures)
set(SPH_OUTPUT_DIR ${CMAKE_BINARY_DIR}/figures)
set(SPH_BENCH_DIR ${CMAKE_BINARY_DIR}/bench)

# Floating-point operations never trap in the solver, and saying so lets the
# compiler vectorise the pair loops' max(0, 2 - q) (it changes no result:
# rounding and NaN and infinity handling stay IEEE).
set(SPH_SOLVER_FLAGS -fno-trapping-math)
# Precompiled headers: Eigen's, which every file that links the solver reads
# through src/sph/particles.hpp, take about 2 s of a typical file's 3 to 4 s
# to compile, in each of the build's 200-odd files. They are compiled once
# per set of flags that they depend on, by a target of their own, into a
# precompiled header that every target linking the solver reuses
# (sph_precompiled(target) below). GCC checks that the flags agree
# (-Winvalid-pch, which CMake turns on) but not all of them: a header
# compiled without the solver's -fno-trapping-math made GCC 12 crash on a file
# compiled with it, so the solver's libraries have a header of their own
# (sph_precompiled(target solver)); -O1 and -O3 share one, as GCC allows.
# The header holds system headers only, so the layers' rule (which of our
# headers a file may include) is unchanged.
# (GCC 12.0 to 12.2 does not carry a #pragma GCC diagnostic into a
# precompiled header, so particles.hpp cannot silence the false warning of
# GCC bug 105593 in its AVX-512 intrinsics there; with AVX-512 on, the
# targets that use it are built with -Wno-maybe-uninitialized. Configure with
# -DSPH_PRECOMPILED_HEADERS=OFF to keep that warning, at the old build time.)
option(SPH_PRECOMPILED_HEADERS "Compile Eigen's headers once and reuse them in every target that links the solver" ON)
if(SPH_PRECOMPILED_HEADERS)
  set(SPH_PRECOMPILED_FLAGS "")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    include(CheckCXXSourceCompiles)
    get_directory_property(options COMPILE_OPTIONS)
    string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${options}")
    check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() {}" SPH_HAS_AVX512)
    if(SPH_HAS_AVX512)
      set(SPH_PRECOMPILED_FLAGS -Wno-maybe-uninitialized)
    endif()
  endif()
  set(source ${CMAKE_BINARY_DIR}/precompiled/precompiled.cpp)   # (written only if it changes)
  file(CONFIGURE OUTPUT ${source} CONTENT "// The target that owns a precompiled header (CMakeLists.txt).\n")
  foreach(host sph_precompiled sph_precompiled_solver)
    add_library(${host} OBJECT ${source})
    target_link_libraries(${host} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
    target_precompile_headers(${host} PRIVATE ${CMAKE_SOURCE_DIR}/src/sph/precompiled.hpp)
    target_compile_options(${host} PRIVATE ${SPH_PRECOMPILED_FLAGS})
  endforeach()
  target_compile_options(sph_precompiled_solver PRIVATE ${SPH_SOLVER_FLAGS})
endif()
# sph_precompiled(target [solver]): the target reuses the precompiled header
# (the solver's, for a copy of the solver library).
function(sph_precompiled target)
  if(SPH_PRECOMPILED_HEADERS)
    set(host sph_precompiled)
    if(ARGN STREQUAL "solver")
      set(host sph_precompiled_solver)
    endif()
    target_precompile_headers(${target} REUSE_FROM ${host})
    target_compile_options(${target} PRIVATE ${SPH_PRECOMPILED_FLAGS})
  endif()
endfunction()

set(SPH_SOLVER_SOURCES
  src/sph/breakdown.cpp
  src/sph/density.cpp
  src/sph/forces.cpp
  src/sph/godunov.cpp
  src/sph/ghosts.cpp
  src/sph/integrate.cpp
  src/sph/leapfrog.cpp
  src/sph/neighbours.cpp
  src/sph/particles.cpp
  src/sph/riemann.cpp
  src/sph/riemann_solvers.cpp
  src/sph/smoothing_length.cpp
  src/sph/steps.cpp
  src/sph/stepping.cpp
  src/sph/viscosity_switch.cpp
)
# The solver library (a function, so that tests/ can build a deliberately
# perturbed copy of it: see tests/perturbations.cmake).
function(sph_solver_library target)
  list(TRANSFORM SPH_SOLVER_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/ OUTPUT_VARIABLE sources)
  add_library(${target} ${sources})
  sph_layer(${target} sph)
  sph_precompiled(${target} solver)
  target_compile_options(${target} PRIVATE ${SPH_SOLVER_FLAGS})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
endfunction()
sph_solver_library(sph_solver)

add_library(sph_io src/io/atomic_file.cpp src/io/csv.cpp src/io/text.cpp src/io/input_file.cpp)
sph_layer(sph_io io)

add_library(sph_scene src/scene/scene.cpp src/scene/scene_source.cpp src/scene/nesting.cpp src/scene/limits.cpp src/scene/physics_keys.cpp src/scene/scene_run.cpp src/scene/measures.cpp)
sph_layer(sph_scene scene)
sph_precompiled(sph_scene)
target_compile_definitions(sph_scene PRIVATE SPH_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_link_libraries(sph_scene PUBLIC sph_solver sph_io PRIVATE tomlplusplus::tomlplusplus)

add_library(sph_plot src/plot/apng.cpp src/plot/canvas.cpp src/plot/figure.cpp src/plot/png.cpp src/plot/text.cpp)
sph_layer(sph_plot plot)
target_compile_definitions(sph_plot PRIVATE SPH_FONT_REGULAR="${SPH_FONT_REGULAR}" SPH_FONT_BOLD="${SPH_FONT_BOLD}")
target_link_libraries(sph_plot PUBLIC sph_io PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype)
# The OpenGL context (src/plot/gl_context.hpp), one small library per back
# end; the canvas calls gl* and plot::GlContext, and each program gets one
# of them: the build's back end, or the other one for a program whose
# property SPH_OTHER_BACKEND is on (the property is read on the program
# being linked). With OSMesa, only OSMesa: libGL (OpenGL::GL) beside it
# would take over the gl* symbols.
function(sph_gl backend)
  add_library(sph_gl_${backend} STATIC src/plot/gl_context_${backend}.cpp)
  target_include_directories(sph_gl_${backend} PRIVATE ${SPH_INCLUDE_ROOTS}/plot)
  if(backend STREQUAL "osmesa")
    target_link_libraries(sph_gl_${backend} PUBLIC PkgConfig::OSMESA)
  else()
    target_link_libraries(sph_gl_${backend} PUBLIC OpenGL::EGL OpenGL::OpenGL)
  endif()
endfunction()
sph_gl(${SPH_RENDERER})
if(SPH_OTHER_RENDERER)
  sph_gl(${SPH_OTHER_RENDERER})
  target_link_libraries(sph_plot INTERFACE
    $<IF:$<BOOL:$<TARGET_PROPERTY:SPH_OTHER_BACKEND>>,sph_gl_${SPH_OTHER_RENDERER},sph_gl_${SPH_RENDERER}>)
else()
  target_link_libraries(sph_plot INTERFACE sph_gl_${SPH_RENDERER})
endif()

add_library(sph_lesson_main src/course/lesson_main.cpp)   # every lesson's main: no solver, no plotting
sph_layer(sph_lesson_main course)
target_compile_definitions(sph_lesson_main PRIVATE SPH_OUTPUT_DIR="${SPH_OUTPUT_DIR}")
function(sph_course_library target solver)
  add_library(${target} ${CMAKE_SOURCE_DIR}/src/course/figures.cpp)
  sph_layer(${target} course)
  sph_precompiled(${target})
  target_link_libraries(${target} PUBLIC ${solver} sph_plot sph_io)
endfunction()
sph_course_library(sph_course sph_solver)

# The `sph` command: scenes from TOML files (scenes/), run from the command line.
# (The command as a library too, for the fuzz test that runs it in one process.)
add_library(sph_cli src/cli/sph_main.cpp src/cli/run.cpp src/cli/paths.cpp src/cli/reference.cpp src/cli/panels.cpp
  src/cli/compare.cpp src/cli/bench.cpp src/cli/report.cpp)
target_include_directories(sph_cli PUBLIC src/cli)
sph_precompiled(sph_cli)
target_link_libraries(sph_cli PUBLIC sph_scene sph_course PRIVATE CLI11::CLI11)
target_compile_definitions(sph_cli PRIVATE SPH_BENCH_DIR="${SPH_BENCH_DIR}")
add_executable(sph_command src/cli/main.cpp)
set_target_properties(sph_command PROPERTIES OUTPUT_NAME sph)
target_link_libraries(sph_command PRIVATE sph_cli)

file(GLOB SPH_LESSON_DIRS RELATIVE ${CMAKE_SOURCE_DIR}/lessons CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*/main.cpp)
list(TRANSFORM SPH_LESSON_DIRS REPLACE "/main.cpp$" "")
list(SORT SPH_LESSON_DIRS)

# sph_changed_copy(copy file from to times [from to times ...]): writes
# `copy`, the text of `file` (relative to the source folder) with each
# `from` replaced by its `to`; configuring fails unless each `from` occurs
# exactly `times` times, so that an edit of the file cannot silently switch
# a change off. (The perturbed copies of tests/perturbations.cmake and the
# learner's catalogued mistakes, tests/learner/catalogue.cmake.) The changes
# travel as a CMake list, which a semicolon would split: write one as @SEMI@.
function(sph_changed_copy copy file)
  set(original ${CMAKE_SOURCE_DIR}/${file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${original})
  file(READ ${original} text)
  set(changes "${ARGN}")   # quoted: a change to nothing ("") is an empty element, kept
  list(LENGTH changes n)
  math(EXPR last "${n} - 1")
  foreach(k RANGE 0 ${last} 3)
    list(SUBLIST changes ${k} 3 change)
    list(GET change 0 from)
    list(GET change 1 to)
    list(GET change 2 times)
    string(REPLACE "@SEMI@" ";" from "${from}")
    string(REPLACE "@SEMI@" ";" to "${to}")
    # How often `from` occurs: the length it removes, over its length.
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
  get_filename_component(folder ${copy} DIRECTORY)
  file(MAKE_DIRECTORY ${folder})
  file(WRITE ${copy}.new "${text}")
  file(COPY_FILE ${copy}.new ${copy} ONLY_IF_DIFFERENT)
endfunction()

# The lessons' own functions: beside each lesson's main.cpp, the plain
# function of each equation it teaches (lessons/NN_topic/*.cpp, declared in
# the .hpp beside it), what the lesson programs run. Each lesson's headers
# are reachable from its own functions and the later lessons' only: every
# lesson has an include root of its own holding one link, to its folder,
# and its functions see the roots of the lessons up to theirs
# (#include "lessons/01_kernel/kernel.hpp"). A lesson's functions are an
# object library (sph_functionsNN): the programs and tests link the objects
# they are given, these or a learner's copy of them (learner.cmake), so the
# choice is made when linking and an edit recompiles one file.
set(SPH_LESSON_NUMBERS "")
set(previous "")
foreach(dir IN LISTS SPH_LESSON_DIRS)
  string(SUBSTRING ${dir} 0 2 number)
  list(APPEND SPH_LESSON_NUMBERS ${number})
  set(SPH_LESSON_DIR_${number} ${dir})
  set(root ${SPH_INCLUDE_ROOTS}/lesson${number})
  file(MAKE_DIRECTORY ${root}/lessons)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lessons/${dir} ${root}/lessons/${dir} SYMBOLIC)
  add_library(sph_lesson${number}_headers INTERFACE)
  target_include_directories(sph_lesson${number}_headers INTERFACE ${root})
  target_link_libraries(sph_lesson${number}_headers INTERFACE ${previous})
  set(previous sph_lesson${number}_headers)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  set(SPH_LESSON_SOURCES_${number} ${sources})
endforeach()
# sph_functions(target number solver sources...): one lesson's functions,
# compiled against a solver (the real one, or a perturbed copy).
function(sph_functions target number solver)
  add_library(${target} OBJECT ${ARGN})
  sph_precompiled(${target})
  target_link_libraries(${target} PUBLIC sph_lesson${number}_headers ${solver})
endfunction()
set(SPH_FUNCTIONS "")   # the lessons' own, one object library each, in lesson order
foreach(number IN LISTS SPH_LESSON_NUMBERS)
  sph_functions(sph_functions${number} ${number} sph_solver ${SPH_LESSON_SOURCES_${number}})
  list(APPEND SPH_FUNCTIONS sph_functions${number})
endforeach()
# What puts them together into sums and steps (src/course/plain_steps.hpp):
# the lesson programs from lesson 03 on run it, with whichever functions
# they link; it calls only those whose option the lesson's model switches on.
function(sph_plain_steps target solver)
  add_library(${target} OBJECT ${CMAKE_SOURCE_DIR}/src/course/plain_steps.cpp)
  sph_precompiled(${target})
  target_include_directories(${target} PUBLIC ${SPH_INCLUDE_ROOTS}/course)
  list(GET SPH_LESSON_NUMBERS -1 last)
  target_link_libraries(${target} PUBLIC sph_lesson${last}_headers ${solver})
endfunction()
sph_plain_steps(sph_plain_steps sph_solver)

# One executable per lesson: lessons/01_kernel/main.cpp -> build/bin/lesson01_kernel,
# linking only the layers it uses: lesson 01 its kernel and the plotter,
# lesson 02 also lesson 01's kernel and CSV files, the others the course's
# shared figures, the steps and every lesson's functions.
# sph_lesson(target dir solver course plain functions...): the functions
# (one object library per lesson, in order) and the steps (plain) are those
# given, for the perturbed copies of tests/perturbations.cmake and the
# learner's build (learner.cmake). The main is compiled once, into the
# object library TARGET_main, and sph_lesson_program(program target) links
# it into another program too: with another lesson's functions, or the
# other OpenGL back end.
function(sph_lesson target dir solver course plain)
  set(functions ${ARGN})
  add_library(${target}_main OBJECT ${CMAKE_SOURCE_DIR}/lessons/${dir}/main.cpp)
  sph_precompiled(${target}_main)
  if(dir MATCHES "^01_")
    target_link_libraries(${target}_main PUBLIC sph_lesson_main ${solver} sph_plot PRIVATE sph_lesson01_headers)
  elseif(dir MATCHES "^02_")
    target_link_libraries(${target}_main PUBLIC sph_lesson_main ${solver} sph_plot sph_io PRIVATE sph_lesson02_headers)
  else()
    list(GET SPH_LESSON_NUMBERS -1 last)
    target_link_libraries(${target}_main PUBLIC sph_lesson_main ${course}
                          PRIVATE sph_lesson${last}_headers)
  endif()
  # (The steps and the functions are linked by the program, not the main:
  # another program may link the same main with other functions.)
  set_target_properties(${target}_main PROPERTIES SPH_LESSON_DIR ${dir} SPH_PLAIN ${plain})
  sph_lesson_program(${target} ${target}_main ${functions})
endfunction()
# sph_lesson_program(program main functions...): a lesson program from a
# compiled main (sph_lesson's TARGET_main) and the given functions.
function(sph_lesson_program program main)
  set(functions ${ARGN})
  get_target_property(dir ${main} SPH_LESSON_DIR)
  get_target_property(plain ${main} SPH_PLAIN)
  add_executable(${program})
  if(dir MATCHES "^01_")   # lessons 01 and 02: their own functions and those before, no steps
    list(SUBLIST functions 0 1 functions)
    set(plain "")
  elseif(dir MATCHES "^02_")
    list(SUBLIST functions 0 2 functions)
    set(plain "")
  endif()
  target_link_libraries(${program} PRIVATE ${main} ${plain} ${functions})
endfunction()
set(SPH_LESSONS "")
foreach(dir IN LISTS SPH_LESSON_DIRS)
  sph_lesson(lesson${dir} ${dir} sph_solver sph_course sph_plain_steps ${SPH_FUNCTIONS})
  list(APPEND SPH_LESSONS lesson${dir})
endforeach()

# `cmake --build build --target figures` regenerates every figure in figures/:
# the lessons', and for each preset scene its final state and its space-time
# image (figures/scene_NAME.png, figures/scene_NAME_spacetime.png), and for
# the scenes whose motion the book shows, their animation
# (figures/scene_NAME_animation.png, about 1 MB each: not all eleven, to keep
# the clone small).
set(SPH_ANIMATED_SCENES blast_waves leblanc)
add_custom_target(figures)
foreach(lesson IN LISTS SPH_LESSONS)
  add_custom_command(TARGET figures POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:${lesson}> ${SPH_FIGURES_DIR}
    COMMENT "Regenerating the figures of ${lesson}")
  add_dependencies(figures ${lesson})
endforeach()
file(GLOB scene_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.toml)
list(SORT scene_files)
foreach(scene_file IN LISTS scene_files)
  get_filename_component(scene ${scene_file} NAME_WE)
  set(run_dir ${CMAKE_BINARY_DIR}/scene-runs/${scene})
  # A scene with no exact solution may have a converged run of our own to
  # draw against (scenes/reference/NAME_nN.csv, made by the command in
  # scenes/reference/README.md).
  file(GLOB reference CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/reference/${scene}_n*.csv)
  set(reference_args "")
  if(reference)
    set(reference_args --reference ${reference})
  endif()
  add_custom_command(TARGET figures POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${run_dir}
    COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:sph_command> run ${scene} --quiet
            --png ${SPH_FIGURES_DIR}/scene_${scene}.png --out ${run_dir} ${reference_args}
    COMMAND ${CMAKE_COMMAND} -E copy ${run_dir}/${scene}_spacetime.png ${SPH_FIGURES_DIR}/scene_${scene}_spacetime.png
    COMMENT "Running the ${scene} scene")
  if(scene IN_LIST SPH_ANIMATED_SCENES)
    add_custom_command(TARGET figures POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy ${run_dir}/${scene}_animation.png ${SPH_FIGURES_DIR}/scene_${scene}_animation.png)
  endif()
endforeach()
add_dependencies(figures sph_command)

include(CTest)
# The learner's track: their own build (SPH_LEARNER_FROM), and the tests of
# the track itself (SPH_LEARNER_TESTS; tests/learner/learner.cmake).
option(SPH_LEARNER_TESTS "Build the tests of the learner's track (the mistake catalogue, the variants, the skeletons)" ON)
include(tests/learner/learner.cmake)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
