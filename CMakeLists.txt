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
option(MICRO3D_PYTHON "Build the Python module (python/) when pybind11, Python 3 and NumPy are found" ON)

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
  # GCC's flow analysis under the sanitizers' instrumentation reports
  # libstdc++'s own std::regex state (bits/std_function.h) as maybe
  # uninitialized in the tests that use <regex>; the Release build, which
  # keeps the warning, has none. Only the sanitizer build drops it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The Python module (python/, issue 27) links the libraries into a shared
# object, so they are compiled position-independent when it is built;
# -fno-semantic-interposition keeps GCC inlining across functions as it does
# without -fPIC (the same bits either way: -ffp-contract=off above).
set(MICRO3D_PYTHON_FOUND OFF)
if(MICRO3D_PYTHON AND MICRO3D_SANITIZE)
  # An ASan-built module cannot be loaded into a Python that was not (the
  # sanitizer's runtime must come first): scripts/test --sanitize checks the
  # C++ code, the plain build the module.
  message(STATUS "micro3d: no Python module in a sanitizer build")
elseif(MICRO3D_PYTHON)
  # Debian's interpreter, whose dist-packages hold python3-numpy and
  # pybind11: the python3 first on a PATH may be a pyenv one with neither.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND AND Python3_NumPy_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(MICRO3D_PYTHON_FOUND ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "micro3d: the Python module, for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "micro3d: no Python module (needs pybind11-dev, python3-dev and python3-numpy; "
                   "scripts/setup installs them)")
  endif()
endif()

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
# After enable_testing: python/ adds its pytest run as a ctest test.
if(MICRO3D_PYTHON_FOUND)
  add_subdirectory(python)
endif()
if(MICRO3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
