# Every dependency comes from a Debian 12 package (tools/setup.sh installs them); none is vendored.
# Headers of dependencies are included as SYSTEM so that -Werror applies to our code only.

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio video calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ZLIB REQUIRED)
# The rehearsal's live view (CivetWeb: HTTP + WebSocket) and prompt (libedit), for the CLI only.
# Debian 12's civetweb CMake config also names the civetweb program (another package), so the
# library is found directly.
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
add_library(civetweb::civetweb UNKNOWN IMPORTED)
set_target_properties(civetweb::civetweb PROPERTIES IMPORTED_LOCATION ${CIVETWEB_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${CIVETWEB_INCLUDE_DIR})
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

include(ImportedTargets)

if(ICUB_TWIN_BUILD_TESTS AND NOT ICUB_TWIN_FUZZ)
  find_package(GTest REQUIRED)
endif()
if(ICUB_TWIN_BUILD_BENCHMARKS AND NOT ICUB_TWIN_FUZZ)
  find_package(benchmark REQUIRED)
endif()
