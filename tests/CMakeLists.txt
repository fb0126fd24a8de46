# GoogleTest suites, mirroring the source folders: one test program per tests/<dir>/*_test.cpp,
# every test case registered with CTest. Label `scenario` for files named *_scenario_test.cpp or
# under tests/end_to_end/ (end-to-end runs of the twin and the pipeline), `unit` for the rest.
# Data sets are found through ICUB_TWIN_SHARED_DIR: by default a folder named shared beside the
# checkout, holding datasets/grocery-10 (tests that need it skip when it is missing).
include(GoogleTest)

set(ICUB_TWIN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (paper, datasets)")

# Sanitizer builds: Mesa keeps driver allocations until exit; LeakSanitizer is told to skip them.
set(test_environment "")
if(ICUB_TWIN_SANITIZE)
  set(test_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
endif()

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${test_sources})
  get_filename_component(stem ${source} NAME_WE)
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  get_filename_component(directory ${relative} DIRECTORY)
  string(REPLACE "/" "_" directory "${directory}")
  set(name ${directory}_${stem})  # e.g. recognition_bce_test
  if(relative MATCHES "^end_to_end/" OR stem MATCHES "_scenario_test$")
    set(label scenario)
  else()
    set(label unit)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE scenarios datasets recognition sim perception vlfeat::vlfeat liblinear::liblinear
                        urdfdom::urdfdom yaml-cpp nlohmann_json::nlohmann_json opencv_imgcodecs
                        icub_twin::gl GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(relative MATCHES "^recognition/")  # kernel tests reach the library's private headers
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/recognition/src)
  endif()
  target_compile_definitions(${name} PRIVATE
    ICUB_TWIN_SHARED_DIR="${ICUB_TWIN_SHARED_DIR}"
    ICUB_TWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ICUB_TWIN_CLI="$<TARGET_FILE:icub-twin>"
    ICUB_TWIN_EXAMPLE_PLUGIN="$<TARGET_FILE:tiny_image_recognizer>")
  icub_twin_target_defaults(${name})
  add_dependencies(${name} icub-twin tiny_image_recognizer)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 900 ENVIRONMENT "${test_environment}"
                       DISCOVERY_TIMEOUT 60)
endforeach()

# Label `cluster`: the generator as a Slurm array job on a real single-node Slurm, brought up by
# tools/cluster/slurm-local.sh (the packages come from tools/setup.sh). Serial: Slurm schedules
# the machine's cores as if it owned them.
add_test(NAME cluster_slurm_array_job
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array_test.sh $<TARGET_FILE:icub-twin>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_slurm_array_job PROPERTIES LABELS cluster TIMEOUT 1200 RUN_SERIAL TRUE)

# Label `scenario`: `icub-twin rehearse` driven through a pseudo-terminal, its saved session
# replayed with `icub-twin run` (Debian's python3, standard library only).
add_test(NAME rehearse_pty_session_replays
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rehearse/rehearse_pty_test.py
                 $<TARGET_FILE:icub-twin> ${CMAKE_CURRENT_BINARY_DIR}/rehearse_pty)
set_tests_properties(rehearse_pty_session_replays PROPERTIES LABELS scenario TIMEOUT 1200)

# Label `scenario`: the rehearsal's live view in headless Chromium (Selenium, chromium-driver).
add_test(NAME rehearse_live_view_in_a_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rehearse/live_view_browser_test.py
                 $<TARGET_FILE:icub-twin> ${CMAKE_CURRENT_BINARY_DIR}/rehearse_browser)
set_tests_properties(rehearse_live_view_in_a_browser PROPERTIES LABELS scenario TIMEOUT 900)
