include(GoogleTest)
# One test executable per module: tests/<module>/*.cpp -> test_<module>.
# Tests find shared data through LION_SHARED_DIR and the repo through LION_SOURCE_DIR.
get_filename_component(LION_SHARED_DIR_DEFAULT ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
set(LION_SHARED_DIR ${LION_SHARED_DIR_DEFAULT} CACHE PATH "The workspace's shared data (tests that need it skip where it is absent)")
# Test-only dependencies: what a module's tests need beyond the module itself (the
# module's library does not depend on them; cmake/CheckModuleIncludes.cmake checks that).
set(LION_TEST_DEPS_lidar lion_io)               # test_real_pair reads the real scan pair (PLY)
set(LION_TEST_DEPS_baselines lion_io lion_eval) # test_wio_husky: the real Husky bag, GPS track
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(mod ${dir} NAME)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  # tests/<module>[_<part>]/ links lion_<module> (and what it depends on), so a module's
  # tests build without the rest of the tree; directories named after no module link all.
  string(REGEX REPLACE "_.*" "" lib ${mod})
  if(TARGET lion_${lib})
    set(test_libs lion_${lib} ${LION_TEST_DEPS_${lib}})
  else()
    set(test_libs ${LION_ALL_MODULES})
  endif()
  add_executable(test_${mod} ${srcs})
  target_link_libraries(test_${mod} PRIVATE ${test_libs} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${mod} PRIVATE
    LION_SHARED_DIR="${LION_SHARED_DIR}" LION_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LION_BINARY_DIR="${CMAKE_BINARY_DIR}" LION_CLI="$<TARGET_FILE:lion>")
  lion_warnings(test_${mod})
  gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# test_cli also tests the `lion` command's line-oriented file writer on its own (a full
# device, short writes), which no library holds.
target_sources(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/apps/lion/line_file.cpp)
target_include_directories(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/apps/lion)
add_dependencies(test_cli lion)  # its cases run the binary
# The MCAP reader tests write files with the reader's own record constants and CRC32
# (src/io/mcap_records.h, internal to lion_io).
target_include_directories(test_io PRIVATE ${CMAKE_SOURCE_DIR}/src/io)
# The MCAP writer tests parse what they write with the same internal record helpers and
# rebuild conformance files with tests/io/mcap_conformance_gen.h.
target_include_directories(test_io_mcapw PRIVATE ${CMAKE_SOURCE_DIR}/src/io ${CMAKE_CURRENT_SOURCE_DIR}/io)
