# icub_common — what every library shares: the one error type, atomic file writes, the strict
# YAML reader, the option tables, progress reports, the per-thread stage timer and the child
# processes spoken to in lines. Knows nothing of the robot.
file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(icub_common STATIC ${common_sources})
add_library(icub_twin::common ALIAS icub_common)
target_include_directories(icub_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
target_link_libraries(icub_common PUBLIC opencv_core yaml-cpp nlohmann_json::nlohmann_json
                                  PRIVATE opencv_imgcodecs)
icub_twin_target_defaults(icub_common)
