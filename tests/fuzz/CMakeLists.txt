# The libFuzzer target (HAULPATH_BUILD_FUZZ=ON, clang only); tools/fuzz.sh runs it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HAULPATH_BUILD_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_project fuzz_project.cpp)
target_link_libraries(fuzz_project PRIVATE haulpath_core_fuzz haulpath_warnings)
target_link_options(fuzz_project PRIVATE -fsanitize=fuzzer)
