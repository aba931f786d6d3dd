# Records small real replays as the fuzzer's seeds (cmake -P script).
file(REMOVE_RECURSE ${CORPUS})
file(MAKE_DIRECTORY ${CORPUS}/seeds ${CORPUS}/work)
foreach(spec "random;1;8" "zealot-cloud;2;12" "vulture-cloud;3;40")
  list(GET spec 0 scenario)
  list(GET spec 1 seed)
  list(GET spec 2 ticks)
  execute_process(COMMAND ${MICRO3D} simulate --scenario ${scenario} --seed ${seed}
                          --ticks ${ticks} --record ${CORPUS}/seeds/${scenario}.m3r
                  RESULT_VARIABLE result OUTPUT_QUIET)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "recording the seed ${scenario} failed")
  endif()
endforeach()
