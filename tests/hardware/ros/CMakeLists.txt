# infosearch-ros-bridge on a real ROS 1 graph (docs/ros.md): rosmaster, the bridge, the fake robot and
# infosearch-cli train, in Python unittest (Debian's python3, which has rospy). Registered only where the bridge is
# built and the ROS tools are installed.
if(NOT TARGET infosearch-ros-bridge)
  return()
endif()
find_program(INFOSEARCH_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(INFOSEARCH_ROSMASTER rosmaster)
find_program(INFOSEARCH_ROSLAUNCH roslaunch)
find_program(INFOSEARCH_ROSTOPIC rostopic)
if(INFOSEARCH_ROS_PYTHON)
  execute_process(COMMAND ${INFOSEARCH_ROS_PYTHON} -c "import rospy, sensor_msgs.msg, geometry_msgs.msg"
    RESULT_VARIABLE _ros_python_status OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT (INFOSEARCH_ROS_PYTHON AND _ros_python_status EQUAL 0 AND INFOSEARCH_ROSMASTER AND INFOSEARCH_ROSLAUNCH
        AND INFOSEARCH_ROSTOPIC))
  message(STATUS "rospy, rosmaster, roslaunch or rostopic not found: the ROS bridge's tests are not registered")
  return()
endif()

# The bridge is not built in the sanitizer stages (hardware/ros/CMakeLists.txt), so this runs in Release only.
add_test(NAME hardware_ros_bridge
  COMMAND ${INFOSEARCH_ROS_PYTHON} -B -m unittest -v test_ros_bridge
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(hardware_ros_bridge PROPERTIES
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;INFOSEARCH_CLI=$<TARGET_FILE:infosearch-cli>;INFOSEARCH_ROS_BRIDGE=$<TARGET_FILE:infosearch-ros-bridge>;INFOSEARCH_ROS_DIR=${PROJECT_SOURCE_DIR}/hardware/ros"
  TIMEOUT 300 LABELS "hardware;ros")
infosearch_set_test_cost(hardware_ros_bridge)
