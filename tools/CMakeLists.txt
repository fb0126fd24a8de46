# The `icub-twin` command line: thin over the libraries. Every tools/cli/*.cpp is compiled in;
# a *_command.cpp registers its subcommands itself (cli/command_registry.hpp).
configure_file(cli/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)
# The live view's page, compiled in as a string (cli/rehearse/live_view_server.cpp).
file(READ cli/rehearse/live_page.html live_page)
configure_file(cli/rehearse/live_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/live_page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cli/rehearse/live_page.html)

file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(icub-twin ${cli_sources})
target_include_directories(icub-twin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(icub-twin PRIVATE scenarios datasets recognition sim perception CLI11::CLI11 spdlog::spdlog
                      nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc Threads::Threads
                      civetweb::civetweb PkgConfig::LIBEDIT ${CMAKE_DL_LIBS})
icub_twin_target_defaults(icub-twin)
install(TARGETS icub-twin RUNTIME DESTINATION bin)

if(ICUB_TWIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
