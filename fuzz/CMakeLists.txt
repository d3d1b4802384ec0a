# One libFuzzer binary per parser (clang only): cmake --preset fuzz && cmake --build --preset fuzz
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRIDNAV_FUZZ needs clang (use the 'fuzz' preset)")
endif()
# The names, once: fuzz/targets.txt (scripts/run_fuzzers.sh reads it too).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt GRIDNAV_FUZZERS REGEX "^[a-z_]+$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
foreach(name IN LISTS GRIDNAV_FUZZERS)
  add_executable(fuzz_${name} fuzz_parsers.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE GRIDNAV_FUZZ_TARGET_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE gridnav_experiments gridnav_report gridnav_config gridnav_io)
endforeach()
