# The `icub-twin` command line: thin over the libraries. Each *_commands.cpp registers subcommands.
configure_file(cli/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)

add_executable(icub-twin
  cli/main.cpp
  cli/demo_command.cpp
)
target_include_directories(icub-twin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(icub-twin PRIVATE scenarios recognition sim CLI11::CLI11 spdlog::spdlog
                      nlohmann_json::nlohmann_json opencv_imgcodecs)
icub_twin_target_defaults(icub-twin)
install(TARGETS icub-twin RUNTIME DESTINATION bin)

if(ICUB_TWIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
