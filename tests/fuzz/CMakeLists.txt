# libFuzzer targets (ICUB_TWIN_FUZZ=ON, clang): one program per tests/fuzz/<name>_fuzz.cpp, each
# feeding bytes to one reader of untrusted input; our refusals (icub::Error) are expected, anything
# else is a finding. Each is a CTest test labelled `fuzz` that fuzzes for ICUB_TWIN_FUZZ_SECONDS
# from a fresh copy of its seed corpus (corpus/<name>/) in the build directory, so the runs never
# write into the source tree; crashes land in <build>/tests/fuzz/<name>/artifacts/.
set(ICUB_TWIN_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test fuzzes (libFuzzer -max_total_time)")

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(target ${source} NAME_WE)  # e.g. scene_spec_fuzz
  string(REGEX REPLACE "_fuzz$" "" name ${target})   # e.g. scene_spec
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE scenarios datasets recognition sim perception icub_common)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  icub_twin_target_defaults(${target})

  set(dictionary "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dictionary ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
                   -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -DDICTIONARY=${dictionary}
                   -DSECONDS=${ICUB_TWIN_FUZZ_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  # The time limit leaves room for loading the corpus and for the report after the last run.
  math(EXPR test_timeout "${ICUB_TWIN_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${test_timeout}
                       ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()
