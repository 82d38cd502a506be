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

if(LION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/LionModule.cmake)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/lion/version.h @ONLY)

# ---- modules (one library per module of DESIGN.md) ------------------------------
# lion_module(NAME DEPS ...): sources are src/NAME/*.cpp, headers include/lion/NAME/.
lion_module(core    DEPS Eigen3::Eigen)
lion_module(config  DEPS lion_core yaml-cpp)
lion_module(io      DEPS lion_core lion_config lion_ros_msgs)
lion_module(imu     DEPS lion_core)
lion_module(lidar   DEPS lion_core lion_config lion_io TBB::tbb)
lion_module(backend DEPS lion_core lion_config lion_imu Ceres::ceres)
lion_module(estimator DEPS lion_core lion_config lion_imu lion_lidar lion_backend)
lion_module(baselines DEPS lion_core lion_config lion_imu lion_lidar)
lion_module(eval    DEPS lion_core lion_io lion_baselines)
lion_module(hero    DEPS lion_core lion_config)
lion_module(sim     DEPS lion_core lion_config lion_io embree)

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
if(LION_BUILD_BENCH)
  add_subdirectory(bench)
endif()
