include(doctest)  # doctest_discover_tests, from doctest-dev

add_library(haulpath_test_main OBJECT test_main.cpp)
target_link_libraries(haulpath_test_main PUBLIC doctest::doctest haulpath_sanitizers)

set(HAULPATH_TESTS
  test_geometry
  test_dubins
  test_reference
  test_point_approach
  test_turntable_entry
  test_turntable_exact
  test_reverse_approach
  test_reverse_rules
  test_arc_arc_edge
  test_approach_objective
  test_kinematics
  test_cost_model
  test_solve
  test_project_file
  test_atomic_file
  test_atomic_kill
  test_report
  test_cli
  test_demo
  test_dxf
  test_cli_export
  test_html_report
  test_image_files
  test_layers
  test_solve_cache
  test_speed_trace
  test_sensitivity
  test_fuzz_mutations
  test_scene_edits
  test_distance
  test_clearance
  test_dxf_import
  test_cli_import
  test_cli_clearance
  test_envelope
  test_trapezoids
  test_leg_planner
  test_solve_planning
  test_plan_memo
  test_path_crossings
  test_crossings
  test_reduce_crossings
  test_crossing_reports
  test_route_tags
)

# Suites whose cases read the large generated site images (below).
set(HAULPATH_SITE_IMAGE_TESTS test_html_report test_render_site_images)

foreach(test ${HAULPATH_TESTS})
  add_executable(${test} ${test}.cpp $<TARGET_OBJECTS:haulpath_test_main>)
  target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${test} PRIVATE haulpath::core_sanitized doctest::doctest haulpath_warnings)
  target_compile_definitions(${test} PRIVATE
    HAULPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HAULPATH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    HAULPATH_CLI_PATH="$<TARGET_FILE:haulpath-cli>"
    HAULPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(properties)
  if(test IN_LIST HAULPATH_SITE_IMAGE_TESTS)
    set(properties PROPERTIES FIXTURES_REQUIRED site_images)
  endif()
  doctest_discover_tests(${test} TEST_PREFIX "${test}: " ${properties})
endforeach()
add_dependencies(test_cli haulpath-cli)
add_dependencies(test_cli_clearance haulpath-cli)
add_dependencies(test_cli_export haulpath-cli)
add_dependencies(test_cli_import haulpath-cli)
add_dependencies(test_reduce_crossings haulpath-cli)

# Large site images, written once a run by the fixture below (tests/test_images.h)
# into a folder of the build tree and removed after; a test run alone makes
# the ones it needs.
set(HAULPATH_GENERATED_IMAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated_images")
add_executable(make_test_images make_test_images.cpp)
target_include_directories(make_test_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(make_test_images PRIVATE PNG::PNG haulpath_warnings)
target_compile_definitions(make_test_images PRIVATE HAULPATH_GENERATED_IMAGE_DIR="${HAULPATH_GENERATED_IMAGE_DIR}")
add_test(NAME generate_site_images COMMAND make_test_images)
set_tests_properties(generate_site_images PROPERTIES FIXTURES_SETUP site_images)
add_test(NAME remove_site_images COMMAND ${CMAKE_COMMAND} -E rm -rf ${HAULPATH_GENERATED_IMAGE_DIR})
set_tests_properties(remove_site_images PROPERTIES FIXTURES_CLEANUP site_images)
function(haulpath_uses_site_images test)
  target_link_libraries(${test} PRIVATE PNG::PNG)
  target_compile_definitions(${test} PRIVATE HAULPATH_GENERATED_IMAGE_DIR="${HAULPATH_GENERATED_IMAGE_DIR}")
endfunction()
haulpath_uses_site_images(test_image_files)
haulpath_uses_site_images(test_html_report)

# UI tests: the shared UI with no display (no GL), sanitized like the core.
if(HAULPATH_BUILD_APP)
  foreach(test test_ui_document test_ui_fields test_ui_view test_ui_editing test_ui_barriers test_ui_files test_ui_calibration
               test_ui_exports test_ui_solver test_ui_path_drawing test_ui_monkey test_ui_import test_ui_planning
               test_ui_crossings test_ui_nudge test_ui_keys test_ui_help test_ui_measure test_ui_layout
               test_ui_multi_select)
    add_executable(${test} ${test}.cpp $<TARGET_OBJECTS:haulpath_test_main>)
    target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${test} PRIVATE haulpath_ui_sanitized doctest::doctest haulpath_warnings)
    target_compile_definitions(${test} PRIVATE HAULPATH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                                               HAULPATH_CLI_PATH="$<TARGET_FILE:haulpath-cli>")
    doctest_discover_tests(${test} TEST_PREFIX "${test}: ")
  endforeach()
endif()

# The report test decodes Chromium's screenshot with stb_image and measures
# its charts' labels with stb_truetype.
find_library(HAULPATH_STB_LIBRARY stb REQUIRED)
target_link_libraries(test_html_report PRIVATE ${HAULPATH_STB_LIBRARY})

# Rendered-image tests: the shared UI drawn through the off-screen shell
# (app/shell_osmesa), sanitized like the rest. libOSMesa leaks a little at
# exit; the suppressions file names that library and nothing else.
if(TARGET haulpath_offscreen_sanitized)
  foreach(test test_render_golden test_render_semantic test_render_interaction test_render_cli
               test_render_renderer test_render_bounds test_render_large_site test_render_site_images)
    add_executable(${test} ${test}.cpp $<TARGET_OBJECTS:haulpath_test_main>)
    target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${test} PRIVATE haulpath_offscreen_sanitized doctest::doctest haulpath_warnings)
    target_compile_definitions(${test} PRIVATE
      HAULPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      HAULPATH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
      HAULPATH_CLI_PATH="$<TARGET_FILE:haulpath-cli>"
      HAULPATH_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
    set(properties ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp")
    if(test IN_LIST HAULPATH_SITE_IMAGE_TESTS)
      list(APPEND properties FIXTURES_REQUIRED site_images)
    endif()
    doctest_discover_tests(${test} TEST_PREFIX "${test}: " PROPERTIES ${properties})
  endforeach()
  add_dependencies(test_render_cli haulpath-cli)
  add_dependencies(test_render_large_site haulpath-cli)
  add_dependencies(test_render_site_images haulpath-cli)
  haulpath_uses_site_images(test_render_site_images)
  # Never run by ctest: rewrites tests/data/golden/*.png from this build.
  add_custom_target(update-goldens
    COMMAND ${CMAKE_COMMAND} -E env HAULPATH_UPDATE_GOLDENS=1
            "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp"
            $<TARGET_FILE:test_render_golden> --test-case=*golden*
    DEPENDS test_render_golden
    COMMENT "Rewriting tests/data/golden/*.png; look at each before committing")
endif()
