# infosearch-ros-bridge (docs/ros.md): the robot protocol served for a robot on a ROS 1 graph. Built only when
# Debian's ROS 1 development packages are there (packaging/install-deps.sh installs them): roscpp and the standard
# message headers, found through their CMake configs without catkin.
find_package(roscpp QUIET)
find_package(std_msgs QUIET)
find_package(sensor_msgs QUIET)
find_package(geometry_msgs QUIET)
if(NOT (roscpp_FOUND AND std_msgs_FOUND AND sensor_msgs_FOUND AND geometry_msgs_FOUND))
  message(STATUS "ROS 1 (roscpp, std_msgs, sensor_msgs, geometry_msgs) not found: infosearch-ros-bridge is not built")
  return()
endif()
# The sanitizer builds leave it out: CI builds and tests it once, in the Release stage (docs/ros.md "Tests").
if(INFOSEARCH_SANITIZE_FLAGS)
  message(STATUS "ROS 1 found, but infosearch-ros-bridge is built only without sanitizers")
  return()
endif()
message(STATUS "ROS 1 found: building infosearch-ros-bridge")

# The only sources that include ROS headers, in C++17: Debian's generated ROS 1 messages use
# std::allocator<void>::rebind, which C++20 removed. Their interfaces are plain C++ (ros_graph.h, ros_node.h).
add_library(infosearch_ros_graph STATIC ros_graph.cpp ros_node.cpp)
set_target_properties(infosearch_ros_graph PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON UNITY_BUILD OFF)
# The ROS headers are the system's: their warnings are not ours.
target_include_directories(infosearch_ros_graph SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS}
  ${sensor_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS})
target_link_libraries(infosearch_ros_graph PRIVATE ${roscpp_LIBRARIES})
infosearch_set_warnings(infosearch_ros_graph)

infosearch_executable(infosearch-ros-bridge
  SOURCES main.cpp bag_recorder.cpp ros_bridge_config.cpp ros_image_png.cpp ros_robot_backend.cpp
  LIBS infosearch::hardware infosearch_ros_graph)
