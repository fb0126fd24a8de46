# Examples the project builds and tests: the recognizer plugin (recognizers/plugin/). It uses
# only the twin's headers; the twin provides everything else when it loads the library.
add_library(tiny_image_recognizer MODULE recognizers/plugin/tiny_image_recognizer.cpp)
target_include_directories(tiny_image_recognizer PRIVATE
  ${PROJECT_SOURCE_DIR}/scenarios/include ${PROJECT_SOURCE_DIR}/recognition/include
  ${PROJECT_SOURCE_DIR}/common/include)
target_link_libraries(tiny_image_recognizer PRIVATE Eigen3::Eigen opencv_core opencv_imgproc
                      nlohmann_json::nlohmann_json)
icub_twin_target_defaults(tiny_image_recognizer)
