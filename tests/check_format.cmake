# Fails when any C++ source of the project is not clang-formatted.
# Every library folder of the layout (scripts/check-layout has the same list),
# the tests and the benchmarks.
set(folders base sim replays loaders recorder nsga2 rundir micro cluster report render experiment app
    python tests benchmarks)
set(sources)
foreach(folder ${folders})
  file(GLOB_RECURSE found ${ROOT}/${folder}/*.cpp ${ROOT}/${folder}/*.hpp)
  list(APPEND sources ${found})
endforeach()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
                RESULT_VARIABLE result ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format would change these files (run clang-format -i):\n${output}")
endif()
