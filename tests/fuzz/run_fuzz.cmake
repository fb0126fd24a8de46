# One bounded fuzz run (tests/fuzz/CMakeLists.txt): a fresh working copy of the seed corpus, so
# what libFuzzer adds stays in the build directory, then the fuzzer with the suite's limits.
#   cmake -DFUZZER=prog -DSEEDS=dir -DWORK=dir [-DDICTIONARY=file] -DSECONDS=n -P run_fuzz.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(COPY ${SEEDS}/ DESTINATION ${WORK}/corpus)

# A fixed seed: the same mutations in the same order on every run (how far they get depends on
# the machine's speed), so a finding in CI can be replayed.
set(arguments -seed=1 -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
              -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/)
if(DICTIONARY)
  list(APPEND arguments -dict=${DICTIONARY})
endif()
execute_process(COMMAND ${FUZZER} ${arguments} ${WORK}/corpus RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  file(GLOB artifacts ${WORK}/artifacts/*)
  message(FATAL_ERROR "${FUZZER} failed (${result}); the input that failed: ${artifacts}")
endif()
