# libscenarios — joins sim and recognition: runs interaction scripts, measures, judges, reports.
# Every src/*.cpp is part of the library (a new component is one new file).
file(GLOB scenarios_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(scenarios STATIC ${scenarios_sources})
add_library(icub_twin::scenarios ALIAS scenarios)
target_include_directories(scenarios PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scenarios PUBLIC sim perception recognition PRIVATE opencv_imgcodecs ${CMAKE_DL_LIBS})
icub_twin_target_defaults(scenarios)
target_compile_definitions(scenarios PRIVATE ICUB_TWIN_VERSION="${PROJECT_VERSION}")
