# icub_common: the project's error type and small shared utilities (no heavy dependencies).
add_library(icub_common STATIC src/error.cpp)
add_library(icub_twin::common ALIAS icub_common)
target_include_directories(icub_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
icub_twin_target_defaults(icub_common)
