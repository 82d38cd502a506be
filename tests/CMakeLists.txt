include(GoogleTest)
# One test executable per module: tests/<module>/*.cpp -> test_<module>.
# Tests find shared data through LION_SHARED_DIR and the repo through LION_SOURCE_DIR.
get_filename_component(LION_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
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
  add_executable(test_${mod} ${srcs})
  target_link_libraries(test_${mod} PRIVATE ${LION_ALL_MODULES} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${mod} PRIVATE
    LION_SHARED_DIR="${LION_SHARED_DIR}" LION_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LION_BINARY_DIR="${CMAKE_BINARY_DIR}" LION_CLI="$<TARGET_FILE:lion>")
  add_dependencies(test_${mod} lion)
  lion_warnings(test_${mod})
  gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
