# Every dependency comes from a Debian 12 package (tools/setup.sh installs them); none is vendored.
# Headers of dependencies are included as SYSTEM so that -Werror applies to our code only.

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio video)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ZLIB REQUIRED)

include(ImportedTargets)

if(ICUB_TWIN_BUILD_TESTS AND NOT ICUB_TWIN_FUZZ)
  find_package(GTest REQUIRED)
endif()
if(ICUB_TWIN_BUILD_BENCHMARKS AND NOT ICUB_TWIN_FUZZ)
  find_package(benchmark REQUIRED)
endif()
