# Fuzzing. The targets' bodies are a small library used by the regression test in every build;
# with TMPRL_FUZZ=ON (clang) each also becomes a libFuzzer program under ASan and UBSan.
# tools/fuzz.sh builds and runs them (docs/reliability.md).
add_library(tmprl_fuzz_targets STATIC targets.cpp)
target_include_directories(tmprl_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tmprl_fuzz_targets PUBLIC tmprl::learning tmprl::sim)
target_compile_definitions(tmprl_fuzz_targets PRIVATE TMPRL_SOURCE_DATA_DIR="${TMPRL_SOURCE_DATA_DIR}")

if(TMPRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TMPRL_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  foreach(target world config occupancy_map)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE tmprl_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
