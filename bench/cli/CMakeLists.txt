# The bathbench command line: one cmd_<name>.cpp per subcommand, listed in commands.cpp.
file(GLOB BATHBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(bathbench_cli STATIC arg_parser.cpp commands.cpp paths.cpp cloud_convert.cpp ${BATHBENCH_COMMAND_SOURCES})
target_include_directories(bathbench_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_cli PRIVATE bathbench_warnings)
foreach(lib bathbench_io bathbench_recorded bathbench_body bathbench_sequence bathbench_registration
            bathbench_pipeline bathbench_harness bathbench_render bathbench_report bathbench_gate)
  if(TARGET ${lib})
    target_link_libraries(bathbench_cli PUBLIC ${lib})
  endif()
endforeach()
target_link_libraries(bathbench_cli PUBLIC nlohmann_json::nlohmann_json)

add_executable(bathbench main.cpp)
target_link_libraries(bathbench PRIVATE bathbench_cli bathbench_warnings)
target_compile_definitions(bathbench_cli PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
