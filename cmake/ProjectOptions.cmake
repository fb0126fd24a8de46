# Warnings-as-errors and sanitizers for the project's own targets only (never for dependencies).

if(ICUB_TWIN_SANITIZE)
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
