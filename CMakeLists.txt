cmake_minimum_required(VERSION 3.25)
project(fracsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRACSPH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FRACSPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FRACSPH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FRACSPH_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# Warnings as errors on the project's own code only (third-party headers are SYSTEM).
add_library(fracsph_warnings INTERFACE)
target_compile_options(fracsph_warnings INTERFACE -Wall -Wextra -Werror)
# GCC 12 at -O2/-O3 reports a false -Wrestrict inside libstdc++ for "literal" + std::string
# (GCC bug 105329, fixed in GCC 13); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(fracsph_warnings INTERFACE -Wno-restrict)
endif()
# The pair loops are written as fixed-width lane chunks (solver/forces.cpp) that the compiler
# turns into SIMD gathers; that needs the machine's vector ISA (AVX2/AVX-512) instead of the
# x86-64 baseline (SSE2, no gathers). Results stay bit-identical between 1 and 2 threads and
# across a restart with the same binary; a binary built for another ISA may differ in the last
# bits (FMA contraction), as with any other compiler change. -fno-math-errno lets sqrt
# vectorise (the pair loops never take the root of a negative number).
option(FRACSPH_NATIVE "Optimise for the build machine's ISA (-march=native)" ON)
if(FRACSPH_NATIVE)
  add_compile_options(-march=native -mprefer-vector-width=512)
endif()
add_compile_options(-fno-math-errno)
# Sources that use Eigen's dense solvers: with -march=native (AVX-512), GCC 12 reports a false
# -Wmaybe-uninitialized inside its own avx512fintrin.h as inlined into Eigen's packet math (the
# `__m512d __Y = __Y;` idiom of _mm512_undefined_pd), and in the sanitizer build also
# -Wuninitialized; it says nothing about our code.
function(fracsph_eigen_sources)
  if(FRACSPH_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-uninitialized")
  endif()
endfunction()
if(FRACSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# The physics version: raised by hand whenever a change alters simulated numbers.
# It is part of every job identity (campaigns rerun only when the physics changes);
# the git commit is stored beside it as provenance.
# 2: the pair loops sum each particle's terms in SIMD lane order (issue 6): last bits differ.
# 3: the liquid model (docs/liquid-model.md): fluid.cohesion long_range is the default (no pair
#    force of eq. 3; an attraction of range 2 h, walls weighted s_fs / far_wall_s_ref), sigma
#    0.246 turns Bo into g, drops settle before gravity, honest sliding velocities.
# 4: drops on walls settle damped (settle.damping 0.02 from relax.time until settled, over a
#    settle.window of 100, settle.max_time 600): undamped, the mu = 0.03 drops of Fig. 5 still
#    oscillated by 10% in height at settle.max_time 300 and none settled; the drop scenes' walls
#    default to wall.velocity_model extrapolated (no slip at the surface; zero slips by 0.17 h),
#    and the Fig. 5 studies use it; new scene fracture.
# 5: the liquid's bulk is held by a many-body repulsion on the attraction's kernel instead of the
#    SPH background pressure (fluid.far_repulsion 10, walls counted with
#    fluid.far_repulsion_wall_weight 1; docs/liquid-model.md): at mu = 0.03 the version-4 liquid
#    oscillated in the shear wave; K = fluid.far_attraction 0.00097 and sigma 0.258 turns Bo into g.
# 6: sessile_droplet ramps gravity inside the damped set-up and settles under it (height and base
#    radius), then measures undamped; its stop rule is the settle rule's drift over stop.window
#    (versions <= 5: R = 3.5 h drops on non-wetting walls settled unspread without gravity, then
#    oscillated for longer than the run). Every other scene's bits are those of version 5.
# 7: the liquid's surface tension is the paper's: fluid.far_attraction 0.0022 (sigma 0.2505 on a
#    planar film; 0.110 at versions 5-6's 0.00097), fluid.surface_tension 0.2505 (the film's sigma;
#    0.258 before, from eq. 6-7's sphere R - h); inclined_wall settles by its base radius as well
#    as its height (versions <= 6: an R = 4 h drop settled unspread before gravity, at 161 deg).
# 8: couette_flow starts from the lattice jittered by up to +-0.2 spacings (initial.jitter,
#    initial.seed): from the perfect lattice the 3 h gap slid in layers and its wall stress swung
#    +-3.5% with the strain. Every other scene keeps version 7's bits.
# 9: a wall core (solver/wall_core.hpp, Monaghan's Lennard-Jones boundary force) for walls of
#    weight above 0.87 (s_fs > 0.05), which drew fluid into their top layer; every wall of the
#    paper's range skips it and keeps version 8's bits.
# 10: the wall weight w grows at 0.43 of its slope above s_fs 0.04 (fluid.far_wall_s_knee,
#    fluid.far_wall_knee_slope): w(0.05) = 0.770 instead of 0.870, theta at 0.05 near the paper's
#    25 deg instead of 7-10 deg; walls up to s_fs 0.04 keep version 9's bits. The flow scenes'
#    default walls (s_fs 0.05) change with it; the wall core now starts at s_fs 0.0633.
# 11: the liquid at 20 particles per h^3 of mass 1.96 (fluid.number_density; 39.2 of mass 1
#    before) at the same mass density 39.2, mu and sigma in mass units; physics.md's linear EOS
#    (c0 = 1) instead of the vdW branch; K = 0.0079282 (sigma 0.2482 on the film), 4 wall layers
#    (1.10 h between the outer planes; 1.18 h before); the shear wave at the paper's mu within 1% (17% fast before). Every scene
#    changes (docs/liquid-model.md, "Physics version 11").
set(FRACSPH_PHYSICS_VERSION 11)
configure_file(solver/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/solver/version.hpp @ONLY)
# The commit is read at every build, not at configure time (cmake/code_version.cmake).
set(FRACSPH_CODE_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/solver/code_version.cpp)
set(FRACSPH_CODE_VERSION_ARGS -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${FRACSPH_CODE_VERSION_CPP}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/code_version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${FRACSPH_CODE_VERSION_ARGS})
add_custom_target(fracsph_code_version ALL COMMAND ${CMAKE_COMMAND} ${FRACSPH_CODE_VERSION_ARGS}
  BYPRODUCTS ${FRACSPH_CODE_VERSION_CPP} COMMENT "code version from git describe" VERBATIM)

add_subdirectory(solver)
add_subdirectory(db)
add_subdirectory(campaign)
add_subdirectory(reports)
add_subdirectory(cli)

if(FRACSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRACSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FRACSPH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
