# make_demo_site draws assets/demo/site.png. The PNG is committed; regenerate it
# deliberately with `cmake --build build --target demo-site`.
find_library(HAULPATH_STB_LIBRARY stb)
set(HAULPATH_DEMO_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
if(HAULPATH_STB_LIBRARY AND EXISTS ${HAULPATH_DEMO_FONT})
  add_executable(make_demo_site demo_site/make_demo_site.cpp)
  target_link_libraries(make_demo_site PRIVATE haulpath_warnings ${HAULPATH_STB_LIBRARY})
  add_custom_target(demo-site
    COMMAND make_demo_site ${PROJECT_SOURCE_DIR}/assets/demo/site.png ${HAULPATH_DEMO_FONT}
    COMMENT "Drawing assets/demo/site.png")
endif()

# reverse_sweep checks the reverse point search against a dense search on
# thousands of random layouts (see its header); not part of the tests.
add_executable(reverse_sweep reverse_sweep/reverse_sweep.cpp)
target_link_libraries(reverse_sweep PRIVATE haulpath::core haulpath_warnings)

# make_demo_barriers traces the demo's barriers and boundary from the same
# layout; `cmake --build build --target demo-barriers` prints them as project
# JSON, for assets/demo/demo.json.
add_executable(make_demo_barriers demo_site/make_demo_barriers.cpp)
target_link_libraries(make_demo_barriers PRIVATE haulpath::clipper haulpath_warnings)
add_custom_target(demo-barriers COMMAND make_demo_barriers COMMENT "Tracing the demo's barriers")
