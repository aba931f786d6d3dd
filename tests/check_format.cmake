# Fails when any C++ source of the project is not clang-formatted.
file(GLOB_RECURSE sources
  ${ROOT}/sim/*.cpp ${ROOT}/sim/*.hpp ${ROOT}/loaders/*.cpp ${ROOT}/loaders/*.hpp
  ${ROOT}/app/*.cpp ${ROOT}/app/*.hpp ${ROOT}/evolve/*.cpp ${ROOT}/evolve/*.hpp
  ${ROOT}/replays/*.cpp ${ROOT}/replays/*.hpp ${ROOT}/render/*.cpp ${ROOT}/render/*.hpp
  ${ROOT}/recorder/*.cpp ${ROOT}/recorder/*.hpp ${ROOT}/report/*.cpp ${ROOT}/report/*.hpp
  ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/benchmarks/*.cpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
                RESULT_VARIABLE result ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format would change these files (run clang-format -i):\n${output}")
endif()
