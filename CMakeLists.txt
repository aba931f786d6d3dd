cmake_minimum_required(VERSION 3.22)
project(micro3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MICRO3D_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(MICRO3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MICRO3D_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MICRO3D_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Bit-identical results are a feature: no fused multiply-add contraction and no
# fast-math, so vector width and instruction selection never change a result.
# -fno-math-errno only lets sqrt vectorise; it does not change any value.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
if(MICRO3D_NATIVE)
  add_compile_options(-march=native)
endif()
if(MICRO3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where the programs look for configs/ when neither --config-dir nor
# MICRO3D_CONFIG_DIR says otherwise.
set(MICRO3D_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/configs" CACHE PATH "Default configs directory")

add_subdirectory(base)
add_subdirectory(sim)
add_subdirectory(replays)
add_subdirectory(loaders)
add_subdirectory(recorder)
add_subdirectory(nsga2)
add_subdirectory(rundir)
add_subdirectory(micro)
add_subdirectory(cluster)
add_subdirectory(report)
add_subdirectory(experiment)
add_subdirectory(app)
add_subdirectory(render)

if(MICRO3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MICRO3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
