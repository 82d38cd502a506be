# Every dependency comes from Debian's packages (scripts/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

# ROS1 message headers and librosbag_storage. Their CMake configs are catkin-generated;
# pluginlib's config runs python3 with ament_package, so configure with /usr/bin first on PATH.
find_package(rosbag_storage REQUIRED)
find_package(roscpp_serialization REQUIRED)
find_package(rostime REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(std_msgs REQUIRED)
find_package(tf2_msgs REQUIRED)
# The bag framing check decompresses bz2 and lz4 chunks itself, with the libraries rosbag uses.
find_package(BZip2 REQUIRED)
find_package(roslz4 REQUIRED)
# The MCAP reader decompresses zstd and lz4 (frame format) chunks with Debian's libzstd and liblz4.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# MCAP's CRC-32 (the zlib polynomial) with Debian's zlib: its crc32_z is several times the
# speed of a byte-wise table.
find_package(ZLIB REQUIRED)
# rosbag2's sqlite3 storage (.db3) is read and written with Debian's libsqlite3.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(lion_ros_msgs INTERFACE)
target_include_directories(lion_ros_msgs SYSTEM INTERFACE
  ${rosbag_storage_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS}
  ${geometry_msgs_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS}
  ${roscpp_serialization_INCLUDE_DIRS} ${rostime_INCLUDE_DIRS})
target_link_libraries(lion_ros_msgs INTERFACE
  ${rosbag_storage_LIBRARIES} ${roscpp_serialization_LIBRARIES} ${rostime_LIBRARIES}
  ${roslz4_LIBRARIES} BZip2::BZip2)

find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# lion_node (LION_BUILD_ROS_NODE): roscpp and diagnostic_msgs, when present (Debian's
# libroscpp-dev, libdiagnostic-msgs-dev). Included as SYSTEM so -Werror stays on our code.
if(LION_BUILD_ROS_NODE)
  find_package(roscpp QUIET)
  find_package(diagnostic_msgs QUIET)
  if(roscpp_FOUND AND diagnostic_msgs_FOUND)
    add_library(lion_roscpp INTERFACE)
    target_include_directories(lion_roscpp SYSTEM INTERFACE ${roscpp_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS})
    target_link_libraries(lion_roscpp INTERFACE ${roscpp_LIBRARIES} lion_ros_msgs)
  endif()
endif()
