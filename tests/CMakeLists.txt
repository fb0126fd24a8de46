# GoogleTest suites, mirroring the libraries. Labels: `unit` (fast, per component) and `scenario`
# (end-to-end runs of the twin and the pipeline). Data sets are found through ICUB_TWIN_SHARED_DIR.
include(GoogleTest)

set(ICUB_TWIN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (paper, datasets)")

# icub_twin_add_test(<name> LABEL <unit|scenario> SOURCES ... LIBRARIES ...)
function(icub_twin_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ICUB_TWIN_SHARED_DIR="${ICUB_TWIN_SHARED_DIR}"
    ICUB_TWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ICUB_TWIN_CLI="$<TARGET_FILE:icub-twin>")
  icub_twin_target_defaults(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

icub_twin_add_test(common_tests LABEL unit
  SOURCES common/dependencies_test.cpp common/error_test.cpp common/cli_test.cpp
  LIBRARIES recognition sim vlfeat::vlfeat liblinear::liblinear urdfdom::urdfdom yaml-cpp
            nlohmann_json::nlohmann_json opencv_imgcodecs icub_twin::gl)
add_dependencies(common_tests icub-twin)
