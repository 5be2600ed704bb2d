cmake_minimum_required(VERSION 3.25)
project(sph_shock_tube VERSION 0.1 LANGUAGES CXX)

# A course in smoothed particle hydrodynamics: the solver and its layers
# (src/, this file), the lessons, each a folder with its manifest
# (lessons/NN_topic/, cmake/lessons.cmake), and their tests (tests/).
# CONTRIBUTING.md walks through it.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)
# sqrt need not set errno (nothing reads it): without this GCC cannot
# vectorise a loop that takes a square root. Short pair loops gain from
# unrolling. Neither changes a result.
add_compile_options(-fno-math-errno -funroll-loops)
# The pair loops vectorise to the machine's own width (AVX2, AVX-512). The
# course is built where it runs; turn this off for a portable binary (the
# two differ in last bits where the CPU fuses multiply-adds, which the
# tests' tolerances allow for).
option(SPH_NATIVE "Compile for this machine's CPU (-march=native)" ON)
if(SPH_NATIVE)
  add_compile_options(-march=native)
endif()
# GNU gold (part of binutils) links the build's many programs in less CPU
# time than ld.bfd, to the same programs.
option(SPH_GOLD "Link with GNU gold where the toolchain has it" ON)
if(SPH_GOLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold SPH_HAS_GOLD)
  if(SPH_HAS_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

# Every dependency is a Debian 12 package (.ci/setup lists them).
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)   # its crc32, for the chunks of animated PNGs
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Freetype REQUIRED)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_file(SPH_FONT_REGULAR DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED NO_DEFAULT_PATH)
find_file(SPH_FONT_BOLD DejaVuSans-Bold.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED NO_DEFAULT_PATH)
# The figures' OpenGL context (src/plot/gl_context.hpp): OSMesa where it is
# installed (Mesa until 25.0), else EGL with no window system. Where both
# are, the tests draw with the other too (label other_backend).
set(SPH_RENDER_BACKEND auto CACHE STRING "The figures' OpenGL context: auto (OSMesa if installed, else EGL), osmesa or egl")
set_property(CACHE SPH_RENDER_BACKEND PROPERTY STRINGS auto osmesa egl)
if(NOT SPH_RENDER_BACKEND MATCHES "^(auto|osmesa|egl)$")
  message(FATAL_ERROR "SPH_RENDER_BACKEND=${SPH_RENDER_BACKEND}: expected auto, osmesa or egl")
endif()
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)
set(SPH_RENDERER ${SPH_RENDER_BACKEND})
if(SPH_RENDERER STREQUAL "auto")
  set(SPH_RENDERER egl)
  if(OSMESA_FOUND)
    set(SPH_RENDERER osmesa)
  endif()
endif()
set(SPH_OTHER_RENDERER "")
if(SPH_RENDERER STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  if(OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND)
    set(SPH_OTHER_RENDERER egl)
  endif()
else()
  find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
  if(OSMESA_FOUND)
    set(SPH_OTHER_RENDERER osmesa)
  endif()
endif()
message(STATUS "Figures: drawn by ${SPH_RENDERER} (SPH_RENDER_BACKEND=${SPH_RENDER_BACKEND})")

# The layers, each a library in its own folder under src/, each lower one
# knowing nothing of those above it: sph_solver (src/sph/), sph_io, sph_scene
# (TOML scenes), sph_plot (figures), sph_course (what the lessons' mains
# share). A layer's headers can be included only by code that links it:
# each target's include root is a folder of the build holding one link, to
# its source folder; and configuring refuses an include that climbs out of
# its folder ("../") to get round that. (The files scanned are the course's
# own, never a learner's copy under lessons/NN_topic/yours/.)
set(SPH_INCLUDE_ROOTS ${CMAKE_BINARY_DIR}/include)
function(sph_layer target folder)
  file(MAKE_DIRECTORY ${SPH_INCLUDE_ROOTS}/${folder})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${folder} ${SPH_INCLUDE_ROOTS}/${folder}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${SPH_INCLUDE_ROOTS}/${folder})
endfunction()
file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/*.[hc]pp tests/*.[hc]pp)
file(GLOB lesson_sources CONFIGURE_DEPENDS lessons/*/*.[hc]pp)
foreach(source IN LISTS sources lesson_sources)
  file(STRINGS ${source} climbing REGEX "^#include \"\\.\\./")
  if(climbing)
    message(FATAL_ERROR "${source}: an include climbs out of its folder (${climbing}); include a layer's header by its layer name")
  endif()
endforeach()

# The committed expected figures, figures/, are written only on purpose (the
# `figures` target, `sph bench --out figures`); a lesson run by hand writes
# into build/figures/, `sph bench` into build/bench/.
set(SPH_FIGURES_DIR ${CMAKE_SOURCE_DIR}/figures)
set(SPH_OUTPUT_DIR ${CMAKE_BINARY_DIR}/figures)
set(SPH_BENCH_DIR ${CMAKE_BINARY_DIR}/bench)

# Floating-point operations never trap in the solver; saying so lets GCC
# vectorise max(0, 2 - q) (rounding and NaN handling stay IEEE).
set(SPH_SOLVER_FLAGS -fno-trapping-math)
# Precompiled headers: Eigen's, which every file linking the solver reads,
# are a large part of a typical file's compile. One per set of flags they
# depend on, reused by every target (sph_precompiled): the solver's own,
# since GCC 12 crashed on a header compiled without -fno-trapping-math.
# GCC 12.0-12.2 does not carry a #pragma GCC diagnostic into a precompiled
# header, so with AVX-512 the false warning of GCC bug 105593 (which
# src/sph/particles.hpp silences) is silenced by flag instead.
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
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/precompiled/precompiled.cpp CONTENT "// The owner of a precompiled header.\n")
  foreach(host sph_precompiled sph_precompiled_solver)
    add_library(${host} OBJECT ${CMAKE_BINARY_DIR}/precompiled/precompiled.cpp)
    target_link_libraries(${host} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
    target_precompile_headers(${host} PRIVATE ${CMAKE_SOURCE_DIR}/src/sph/precompiled.hpp)
    target_compile_options(${host} PRIVATE ${SPH_PRECOMPILED_FLAGS})
  endforeach()
  target_compile_options(sph_precompiled_solver PRIVATE ${SPH_SOLVER_FLAGS})
endif()
function(sph_precompiled target)   # [solver]: the solver's header
  if(SPH_PRECOMPILED_HEADERS)
    set(host sph_precompiled)
    if(ARGN STREQUAL "solver")
      set(host sph_precompiled_solver)
    endif()
    target_precompile_headers(${target} REUSE_FROM ${host})
    target_compile_options(${target} PRIVATE ${SPH_PRECOMPILED_FLAGS})
  endif()
endfunction()

file(GLOB sources CONFIGURE_DEPENDS src/io/*.cpp)
add_library(sph_io ${sources})
sph_layer(sph_io io)

file(GLOB sources CONFIGURE_DEPENDS src/plot/*.cpp)
list(FILTER sources EXCLUDE REGEX "/gl_context_[a-z]+\\.cpp$")
add_library(sph_plot ${sources})
sph_layer(sph_plot plot)
target_compile_definitions(sph_plot PRIVATE SPH_FONT_REGULAR="${SPH_FONT_REGULAR}" SPH_FONT_BOLD="${SPH_FONT_BOLD}")
target_link_libraries(sph_plot PUBLIC sph_io PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype)
# One small library per OpenGL back end; a program gets the build's, or the
# other one if its property SPH_OTHER_BACKEND is on. With OSMesa, only
# OSMesa: libGL beside it would take over the gl* symbols.
foreach(backend ${SPH_RENDERER} ${SPH_OTHER_RENDERER})
  add_library(sph_gl_${backend} STATIC src/plot/gl_context_${backend}.cpp)
  target_include_directories(sph_gl_${backend} PRIVATE ${SPH_INCLUDE_ROOTS}/plot)
  if(backend STREQUAL "osmesa")
    target_link_libraries(sph_gl_${backend} PUBLIC PkgConfig::OSMESA)
  else()
    target_link_libraries(sph_gl_${backend} PUBLIC OpenGL::EGL OpenGL::OpenGL)
  endif()
endforeach()
if(SPH_OTHER_RENDERER)
  target_link_libraries(sph_plot INTERFACE
    $<IF:$<BOOL:$<TARGET_PROPERTY:SPH_OTHER_BACKEND>>,sph_gl_${SPH_OTHER_RENDERER},sph_gl_${SPH_RENDERER}>)
else()
  target_link_libraries(sph_plot INTERFACE sph_gl_${SPH_RENDERER})
endif()

add_library(sph_lesson_main src/course/lesson_main.cpp)   # the frame of every lesson's main
sph_layer(sph_lesson_main course)
target_compile_definitions(sph_lesson_main PRIVATE SPH_OUTPUT_DIR="${SPH_OUTPUT_DIR}")

# The solver (src/sph/), what the lessons' mains share (src/course/), and
# the lessons, from their manifests: their functions, programs and figures.
include(cmake/lessons.cmake)

file(GLOB sources CONFIGURE_DEPENDS src/scene/*.cpp)
add_library(sph_scene ${sources})
sph_layer(sph_scene scene)
sph_precompiled(sph_scene)
target_compile_definitions(sph_scene PRIVATE SPH_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_link_libraries(sph_scene PUBLIC sph_solver sph_io PRIVATE tomlplusplus::tomlplusplus)

# The `sph` command (and as a library, for the fuzz test that runs it in one process).
file(GLOB sources CONFIGURE_DEPENDS src/cli/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
add_library(sph_cli ${sources})
target_include_directories(sph_cli PUBLIC src/cli)
sph_precompiled(sph_cli)
target_link_libraries(sph_cli PUBLIC sph_scene sph_course PRIVATE CLI11::CLI11)
target_compile_definitions(sph_cli PRIVATE SPH_BENCH_DIR="${SPH_BENCH_DIR}")
add_executable(sph_command src/cli/main.cpp)
set_target_properties(sph_command PROPERTIES OUTPUT_NAME sph)
target_link_libraries(sph_command PRIVATE sph_cli)

include(CTest)
option(SPH_LEARNER_TESTS "Build the tests of the learner's track (the mistake catalogue, the variants, the skeletons)" ON)
include(tests/learner/learner.cmake)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
