add_executable(haulpath-cli cli_main.cpp)
target_link_libraries(haulpath-cli PRIVATE haulpath::core haulpath_warnings)
