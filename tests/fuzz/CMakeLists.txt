# The libFuzzer target of the replay reader, built with clang when it is
# installed and can link -fsanitize=fuzzer (the project itself builds with
# any C++20 compiler). replays/ depends on the standard library only, so its
# sources compile here on their own.
find_program(MICRO3D_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16)
if(NOT MICRO3D_CLANGXX)
  message(STATUS "clang++ not found: the replay reader fuzzer is not built")
  return()
endif()
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
file(MAKE_DIRECTORY ${probe_dir})
file(WRITE ${probe_dir}/probe.cpp
     "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
execute_process(COMMAND ${MICRO3D_CLANGXX} -fsanitize=fuzzer ${probe_dir}/probe.cpp -o ${probe_dir}/probe
                RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "${MICRO3D_CLANGXX} cannot link -fsanitize=fuzzer: the replay reader fuzzer is not built")
  return()
endif()

file(GLOB replay_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/replays/*.cpp
     ${PROJECT_SOURCE_DIR}/base/atomic_file.cpp ${PROJECT_SOURCE_DIR}/base/text_formats.cpp)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/micro3d_replay_fuzzer)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${MICRO3D_CLANGXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION -I${PROJECT_SOURCE_DIR}
          ${replay_sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_reader_fuzzer.cpp -o ${fuzzer}
  DEPENDS ${replay_sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_reader_fuzzer.cpp
  COMMENT "Building the replay reader fuzzer with ${MICRO3D_CLANGXX}"
  VERBATIM)
add_custom_target(replay_reader_fuzzer ALL DEPENDS ${fuzzer})

# A short fuzzing session in the suite, seeded with real replays: the
# fixture records them, the fuzzer mutates them for a bounded number of runs.
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME replay_fuzz_seed_corpus
         COMMAND ${CMAKE_COMMAND} -DMICRO3D=$<TARGET_FILE:micro3d> -DCORPUS=${corpus}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.cmake)
set_tests_properties(replay_fuzz_seed_corpus PROPERTIES FIXTURES_SETUP replay_fuzz_corpus)
add_test(NAME replay_reader_fuzz
         COMMAND ${fuzzer} -runs=30000 -max_len=16384 -rss_limit_mb=2048 -timeout=10
                 -seed=1 ${corpus}/work ${corpus}/seeds)
set_tests_properties(replay_reader_fuzz PROPERTIES FIXTURES_REQUIRED replay_fuzz_corpus TIMEOUT 300)
