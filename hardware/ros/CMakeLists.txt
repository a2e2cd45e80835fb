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
# The camera through image_transport where libimage-transport-dev is there (docs/ros.md "Camera"). Its CMake package
# needs ROS 2's pluginlib CMake and does not configure here, so the header and the library are found directly (the
# library itself needs no more than its own shared dependencies).
find_path(INFOSEARCH_IMAGE_TRANSPORT_INCLUDE image_transport/image_transport.h)
find_library(INFOSEARCH_IMAGE_TRANSPORT_LIBRARY image_transport)
if(INFOSEARCH_IMAGE_TRANSPORT_INCLUDE AND INFOSEARCH_IMAGE_TRANSPORT_LIBRARY)
  message(STATUS "image_transport found: the bridge's camera goes through it")
  target_include_directories(infosearch_ros_graph SYSTEM PRIVATE ${INFOSEARCH_IMAGE_TRANSPORT_INCLUDE})
  target_link_libraries(infosearch_ros_graph PRIVATE ${INFOSEARCH_IMAGE_TRANSPORT_LIBRARY})
  target_compile_definitions(infosearch_ros_graph PRIVATE INFOSEARCH_ROS_IMAGE_TRANSPORT)
else()
  message(STATUS "image_transport not found: the bridge subscribes to the raw sensor_msgs/Image topic")
endif()
infosearch_set_warnings(infosearch_ros_graph)

infosearch_executable(infosearch-ros-bridge
  SOURCES main.cpp bag_recorder.cpp ros_bridge_config.cpp ros_image_png.cpp ros_robot_backend.cpp
  LIBS infosearch::hardware infosearch_ros_graph)

# Installed as the ROS package infosearch_ros beside the bridge template (docs/ros.md "Installed"): with
# share/infosearch-studio/ros on ROS_PACKAGE_PATH, `roslaunch infosearch_ros infosearch_bridge.launch` runs the
# installed bridge (bridge_node finds infosearch-ros-bridge on PATH), and fake_robot.py finds the template's toy robot
# at ../bridge-template as in the source tree.
include(GNUInstallDirs)
install(TARGETS infosearch-ros-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(INFOSEARCH_ROS_SHARE ${CMAKE_INSTALL_DATADIR}/infosearch-studio/ros)
install(FILES package.xml DESTINATION ${INFOSEARCH_ROS_SHARE})
install(FILES launch/infosearch_bridge.launch DESTINATION ${INFOSEARCH_ROS_SHARE}/launch)
install(PROGRAMS bridge_node fake_robot.py DESTINATION ${INFOSEARCH_ROS_SHARE})
