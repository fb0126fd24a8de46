# libperception — what runs on any camera frame: the motion detector and its rotation-compensated
# background, image boxes and crops, the pinhole camera model, the table-top candidate finder.
# Knows nothing of MuJoCo, so it runs on real iCub frames as well as on the twin's.
file(GLOB perception_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(perception STATIC ${perception_sources})
add_library(icub_twin::perception ALIAS perception)
target_include_directories(perception PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(perception PUBLIC icub_common Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d)
icub_twin_target_defaults(perception)
