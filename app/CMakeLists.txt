add_executable(haulpath-cli cli_main.cpp)
target_link_libraries(haulpath-cli PRIVATE haulpath::core haulpath_warnings)

if(NOT HAULPATH_BUILD_APP)
  return()
endif()

# The UI: one library, no GL linked (textures go through ui::TextureUploader,
# which each shell backs with the GL it links). Built twice, like the core:
# optimised for the shells, with the sanitizers for the tests.
set(HAULPATH_UI_SOURCES
  ui/app_ui.cpp
  ui/backdrop.cpp
  ui/calibration_tools.cpp
  ui/canvas.cpp
  ui/colours.cpp
  ui/conflict_markers.cpp
  ui/crossing_actions.cpp
  ui/crossing_markers.cpp
  ui/selection_actions.cpp
  ui/envelope_drawing.cpp
  ui/via_knobs.cpp
  ui/exports.cpp
  ui/file_browser.cpp
  ui/files.cpp
  ui/handles.cpp
  ui/help_menu.cpp
  ui/image_export.cpp
  ui/inspector.cpp
  ui/key_taps.cpp
  ui/keys.cpp
  ui/parameters_panel.cpp
  ui/line_wrap.cpp
  ui/measure_tool.cpp
  ui/multi_select.cpp
  ui/nudge.cpp
  ui/number_field.cpp
  ui/outline_drawing.cpp
  ui/outline_editing.cpp
  ui/outline_inspector.cpp
  ui/solver_panel.cpp
  ui/path_drawing.cpp
  ui/route_numbers.cpp
  ui/recovery.cpp
  ui/results_table.cpp
  ui/selection_edits.cpp
  ui/selection.cpp
  ui/sensitivity_panel.cpp
  ui/settings.cpp
  ui/site_image.cpp
  ui/speed_profile.cpp
  ui/theme.cpp
  ui/toolbar.cpp
  ui/ui_state.cpp
  ui/document.cpp
  ui/view.cpp
)

function(haulpath_ui_library name core)
  add_library(${name} STATIC ${HAULPATH_UI_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ui)
  target_link_libraries(${name} PUBLIC ${core} haulpath_imgui PRIVATE haulpath_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE HAULPATH_VERSION="${PROJECT_VERSION}")
endfunction()

haulpath_ui_library(haulpath_ui haulpath::core)
if(HAULPATH_BUILD_TESTS)
  haulpath_ui_library(haulpath_ui_sanitized haulpath::core_sanitized haulpath_sanitizers)
endif()

add_library(haulpath_shell_common STATIC shell_common/assets.cpp)
target_include_directories(haulpath_shell_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/shell_common)
target_compile_definitions(haulpath_shell_common PRIVATE HAULPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(haulpath_shell_common PRIVATE haulpath_warnings)

# gl_renderer.cpp and gl_textures.cpp are compiled into each shell against the
# GL that shell links.
add_executable(haulpath shell_glfw/main.cpp shell_common/gl_renderer.cpp shell_common/gl_textures.cpp)
target_link_libraries(haulpath PRIVATE haulpath_ui haulpath_shell_common haulpath_gui_glfw haulpath_warnings)
add_subdirectory(shell_osmesa)
