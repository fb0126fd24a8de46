# The `icub-twin` command line: thin over the libraries. Every tools/cli/*.cpp is compiled in;
# a *_command.cpp registers its subcommands itself (cli/command_registry.hpp).
configure_file(cli/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)

file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(icub-twin ${cli_sources})
target_include_directories(icub-twin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(icub-twin PRIVATE scenarios datasets recognition sim perception CLI11::CLI11 spdlog::spdlog
                      nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc Threads::Threads)
icub_twin_target_defaults(icub-twin)
install(TARGETS icub-twin RUNTIME DESTINATION bin)

if(ICUB_TWIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
