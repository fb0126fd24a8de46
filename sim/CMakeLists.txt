# libsim — the digital twin: MuJoCo world, robot, cameras, controllers, demonstrator.
# Knows nothing of recognition. Its rooms (src/<room>/, include/sim/<room>/): model, objects,
# runtime, control, exploration. Every src/<room>/*.cpp is part of the library; the GL backend is
# one file of src/runtime/gl/, chosen at build time (MuJoCo loads one GL backend per process).
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
if(ICUB_TWIN_GL_BACKEND STREQUAL "OSMESA")
  list(APPEND sim_sources src/runtime/gl/osmesa_context.cpp)
else()
  list(APPEND sim_sources src/runtime/gl/egl_context.cpp)
endif()

add_library(sim STATIC ${sim_sources})
add_library(icub_twin::sim ALIAS sim)
target_include_directories(sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:include>
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(sim PRIVATE ICUB_TWIN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(sim
  PUBLIC icub_common perception mujoco::mujoco Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE icub_twin::gl opencv_imgcodecs nlohmann_json::nlohmann_json yaml-cpp urdfdom::urdfdom Threads::Threads)
icub_twin_target_defaults(sim)
