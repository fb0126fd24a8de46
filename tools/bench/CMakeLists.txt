# Google Benchmark programs, one per tools/bench/*_bench.cpp (speed is measured here and by
# `icub-twin bench`, never asserted in tests). Run e.g. build/tools/bench/recognition_features_bench.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE scenarios datasets recognition sim perception benchmark::benchmark
                        opencv_imgcodecs opencv_imgproc)
  icub_twin_target_defaults(${name})
endforeach()
