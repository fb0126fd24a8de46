# libscenarios — joins sim and recognition: runs interaction scripts, measures, judges, reports.
add_library(scenarios STATIC
  src/first_light.cpp
)
add_library(icub_twin::scenarios ALIAS scenarios)
target_include_directories(scenarios PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(scenarios PUBLIC sim recognition PRIVATE opencv_imgcodecs)
icub_twin_target_defaults(scenarios)
