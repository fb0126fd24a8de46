# librecognition — images in, labels out (the paper's coding-pooling pipeline).
# Knows nothing of simulation; link it alone to use it on real images.
# Its rooms (src/<room>/): features, coding, atom_search, pooling, classification, pipeline,
# evaluation; every src/<room>/*.cpp is part of the library (a new component is one new file).
file(GLOB recognition_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(recognition STATIC ${recognition_sources})
add_library(icub_twin::recognition ALIAS recognition)
target_include_directories(recognition PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(recognition
  PUBLIC icub_common Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json
  PRIVATE vlfeat::vlfeat openblas::openblas liblinear::liblinear opencv_imgcodecs ZLIB::ZLIB Threads::Threads)
icub_twin_target_defaults(recognition)
