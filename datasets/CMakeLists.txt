# libdatasets — synthetic iCubWorld datasets: the generator and its plan, the on-disk layouts and
# the writers. Drives the twin (sim) through its exploration sessions.
# src/release_check/: the checker of released iCubWorld Transformations trees.
file(GLOB datasets_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/release_check/*.cpp)
add_library(datasets STATIC ${datasets_sources})
add_library(icub_twin::datasets ALIAS datasets)
target_include_directories(datasets PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(datasets PUBLIC sim perception icub_common
                               PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json Threads::Threads)
icub_twin_target_defaults(datasets)
target_compile_definitions(datasets PRIVATE ICUB_TWIN_VERSION="${PROJECT_VERSION}")
