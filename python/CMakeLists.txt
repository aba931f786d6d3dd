# The Python module (issue 20): `import micro3d` with build/python on
# PYTHONPATH. It calls the command line's own code paths (the loaders, the
# evaluation problem, the recorder, the replay reader), never copies of them,
# so Python gets the same bits as `micro3d evaluate` and `micro3d simulate`.
# Built only when the top level found pybind11, Python 3 and NumPy
# (MICRO3D_PYTHON_FOUND), which also made every library position-independent.
# NO_EXTRAS: no link-time optimisation, so the module runs the libraries'
# code exactly as compiled for the programs.
pybind11_add_module(micro3d_python MODULE NO_EXTRAS
  module.cpp
  py_common.cpp
  py_config.cpp
  py_evaluate.cpp
  py_outcome.cpp
  py_simulate.cpp
  py_skirmish.cpp)
target_link_libraries(micro3d_python PRIVATE micro3d_experiment micro3d_micro micro3d_recorder
  micro3d_replays micro3d_loaders micro3d_sim)
target_compile_definitions(micro3d_python PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}")
# build/python/micro3d.cpython-*.so: the module is called micro3d (the
# target cannot be: that name is the command line's).
set_target_properties(micro3d_python PROPERTIES OUTPUT_NAME micro3d
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")

if(MICRO3D_BUILD_TESTS)
  # pytest against the programs of this build: the tests compare the module
  # with `micro3d evaluate`, `micro3d simulate` and their replays.
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
                  RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(WARNING "micro3d: ${Python3_EXECUTABLE} has no pytest (python3-pytest): "
                    "the Python tests are not run")
  else()
    add_test(NAME python.pytest
             COMMAND "${Python3_EXECUTABLE}" -m pytest "${CMAKE_CURRENT_SOURCE_DIR}/tests" -q
                     -p no:cacheprovider)
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MICRO3D_BINARY=$<TARGET_FILE:micro3d>;MICRO3D_RENDER_BINARY=$<TARGET_FILE:micro3d-render>")
  endif()
endif()
