cmake_minimum_required(VERSION 3.22)
project(lion_cpp VERSION 0.1.0 LANGUAGES CXX)

# Release when no build type is given; an explicit -DCMAKE_BUILD_TYPE always wins.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(LION_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LION_WERROR "Treat warnings in our own code as errors" ON)
option(LION_BUILD_TESTS "Build the unit tests" ON)
option(LION_BUILD_BENCH "Build the benchmarks" ON)
option(LION_BUILD_ROS_NODE "Build lion_node when roscpp is found" ON)
option(LION_FUZZ "Link the fuzz targets with libFuzzer (clang; docs/fuzzing.md)" OFF)

if(LION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LION_FUZZ)
  # libFuzzer's coverage instrumentation on all our code, ASan and UBSan with it; the fuzz
  # targets link the libFuzzer main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

include(cmake/Dependencies.cmake)
include(cmake/LionModule.cmake)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/lion/version.h @ONLY)

# ---- modules (one library per module; docs/architecture.md) ----------------------
# lion_module(NAME DEPS ...): sources are src/NAME/*.cpp, headers include/lion/NAME/.
lion_module(core    DEPS Eigen3::Eigen)
lion_module(config  DEPS lion_core yaml-cpp)
lion_module(io      DEPS lion_core lion_config lion_ros_msgs PkgConfig::ZSTD PkgConfig::LZ4 PkgConfig::SQLITE3 ZLIB::ZLIB)
lion_module(imu     DEPS lion_core lion_config)
lion_module(lidar   DEPS lion_core lion_config TBB::tbb)
lion_module(backend DEPS lion_core lion_config lion_imu Ceres::ceres)
lion_module(estimator DEPS lion_core lion_config lion_imu lion_lidar lion_backend)
lion_module(baselines DEPS lion_core lion_config lion_imu)
lion_module(eval    DEPS lion_core lion_io)
lion_module(hero    DEPS lion_core lion_config lion_estimator lion_baselines)
lion_module(pipeline DEPS lion_core lion_config lion_estimator lion_baselines lion_hero)
lion_module(sim     DEPS lion_core lion_config lion_io embree)
lion_write_module_deps()

# ---- the lion CLI ------------------------------------------------------------------
file(GLOB LION_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/lion/*.cpp)
add_executable(lion ${LION_CLI_SOURCES})
target_link_libraries(lion PRIVATE ${LION_ALL_MODULES} CLI11::CLI11 spdlog::spdlog)
target_include_directories(lion PRIVATE ${CMAKE_SOURCE_DIR}/apps/lion ${CMAKE_BINARY_DIR}/generated)
lion_warnings(lion)
set_target_properties(lion PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(LION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(LION_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- lion_node: LION as a ROS1 node (apps/lion_node, docs/modules/apps.md) --------------
# The ROS-free parts (reorder buffer, live input, keyframe cloud) are a library that tests/ros links
# whether or not roscpp is there; the node itself is built when roscpp is found.
add_library(lion_node_core STATIC apps/lion_node/reorder_buffer.cpp apps/lion_node/live_input.cpp
                                  apps/lion_node/keyframe_cloud.cpp)
target_include_directories(lion_node_core PUBLIC ${CMAKE_SOURCE_DIR}/apps/lion_node)
target_link_libraries(lion_node_core PUBLIC lion_core lion_lidar lion_estimator)
lion_warnings(lion_node_core)
if(TARGET lion_roscpp)
  add_executable(lion_node apps/lion_node/main.cpp apps/lion_node/lion_node.cpp apps/lion_node/node_settings.cpp
                           apps/lion_node/ros_outputs.cpp)
  target_link_libraries(lion_node PRIVATE lion_node_core ${LION_ALL_MODULES} lion_roscpp)
  lion_warnings(lion_node)
  set_target_properties(lion_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  # A ROS package "lion" in the build tree, so roslaunch finds the node without catkin:
  # ROS_PACKAGE_PATH=<build>/ros roslaunch launch/lion.launch
  configure_file(apps/lion_node/package.xml ${CMAKE_BINARY_DIR}/ros/lion/package.xml COPYONLY)
  file(CREATE_LINK ${CMAKE_BINARY_DIR}/bin/lion_node ${CMAKE_BINARY_DIR}/ros/lion/lion_node SYMBOLIC)
elseif(LION_BUILD_ROS_NODE)
  message(STATUS "lion_node: roscpp or diagnostic_msgs not found; the ROS node is not built")
endif()
if(LION_BUILD_TESTS)
  if(TARGET test_ros)
    target_link_libraries(test_ros PRIVATE lion_node_core)
  endif()
  if(TARGET test_pipeline)
    target_link_libraries(test_pipeline PRIVATE lion_sim)  # simulated input for the pipelines
  endif()
  # A real roscore + lion_node + rosbag play/record (tests/ros/ros_node_test.py).
  if(TARGET lion_node)
    set(LION_ROS_TEST_ARGS --lion $<TARGET_FILE:lion> --node $<TARGET_FILE:lion_node>)
  else()
    set(LION_ROS_TEST_ARGS --skip "lion_node was not built (roscpp not found at configure time)")
  endif()
  # The include directions of the architecture (cmake/CheckModuleIncludes.cmake).
  add_test(NAME architecture_include_directions
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DDEPS_FILE=${CMAKE_BINARY_DIR}/module_deps.cmake
                   -P ${CMAKE_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake)
  add_test(NAME ros_node_live
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/ros/ros_node_test.py ${LION_ROS_TEST_ARGS}
                   --work ${CMAKE_BINARY_DIR}/ros_node_test)
  set_tests_properties(ros_node_live PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()
