# Warnings-as-errors and sanitizers for the project's own targets only (never for dependencies).

if(ICUB_TWIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ICUB_TWIN_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(ICUB_TWIN_SANITIZE)
    message(FATAL_ERROR "ICUB_TWIN_FUZZ already builds with ASan and UBSan; leave ICUB_TWIN_SANITIZE off")
  endif()
  # Coverage instrumentation for libFuzzer in every project object; the targets add the fuzzer's
  # main (tests/fuzz/CMakeLists.txt). UBSan findings abort, so libFuzzer keeps them as crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
elseif(ICUB_TWIN_SANITIZE)
  # Applied globally so that tests, tools and libraries share one instrumented runtime.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# icub_twin_target_defaults(<target>): the flags every project target gets.
function(icub_twin_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(ICUB_TWIN_SANITIZE)
    # gcc 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function) once
    # the ASan instrumentation is in; its manual warns that sanitizers cause such false positives.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
