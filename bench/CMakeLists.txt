# Google Benchmark kernels: bench/*.cpp -> one executable each (bench_<name>).
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE ${LION_ALL_MODULES} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE LION_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared" LION_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 LION_BINARY_DIR="${CMAKE_BINARY_DIR}")
  lion_warnings(bench_${name})
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
