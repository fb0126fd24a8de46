# libsim — the digital twin: MuJoCo world, robot, cameras, controllers, demonstrator.
# Knows nothing of recognition.
if(ICUB_TWIN_GL_BACKEND STREQUAL "OSMESA")
  set(gl_context_source src/gl_context_osmesa.cpp)
else()
  set(gl_context_source src/gl_context_egl.cpp)
endif()

add_library(sim STATIC
  ${gl_context_source}
  src/mujoco_model.cpp
)
add_library(icub_twin::sim ALIAS sim)
target_include_directories(sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:include>)
target_link_libraries(sim
  PUBLIC icub_common mujoco::mujoco Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE icub_twin::gl opencv_imgcodecs yaml-cpp urdfdom::urdfdom Threads::Threads)
icub_twin_target_defaults(sim)
