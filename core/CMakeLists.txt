set(HAULPATH_CORE_SOURCES
  src/geometry.cpp
  src/fast_math.cpp
  src/path.cpp
  src/dubins.cpp
  src/point_approach.cpp
  src/turntable_entry.cpp
  src/turntable_entry_exact.cpp
  src/reverse_approach.cpp
  src/approach_objective.cpp
  src/arc_arc_edge.cpp
  src/arc_arc_edge_walk.cpp
  src/reverse_point_search.cpp
  src/reverse_rule.cpp
  src/kinematics.cpp
  src/cost_model.cpp
  src/scene.cpp
  src/route.cpp
  src/solve.cpp
  src/project_file.cpp
  src/report.cpp
  src/atomic_file.cpp
  src/dxf_export.cpp
  src/html_report.cpp
  src/report_map.cpp
  src/report_speed_chart.cpp
  src/image_size.cpp
)

# The core is built twice: optimised for the programs and benchmarks, and with
# the sanitizers for the tests.
function(haulpath_core_library name)
  add_library(${name} STATIC ${HAULPATH_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC nlohmann_json::nlohmann_json PRIVATE haulpath_warnings ${ARGN})
  # errno is never read, so sqrt can stay a single instruction.
  target_compile_options(${name} PRIVATE -fno-math-errno)
endfunction()

haulpath_core_library(haulpath_core)
add_library(haulpath::core ALIAS haulpath_core)

if(HAULPATH_BUILD_TESTS)
  haulpath_core_library(haulpath_core_sanitized haulpath_sanitizers)
  target_link_libraries(haulpath_core_sanitized PUBLIC haulpath_sanitizers)
  add_library(haulpath::core_sanitized ALIAS haulpath_core_sanitized)
endif()
