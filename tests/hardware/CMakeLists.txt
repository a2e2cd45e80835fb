# One QTest executable per tests/hardware/test_*.cpp. The tests that run the robot link over loopback start threads
# of ours (the link's and the bridge server's) and are listed in INFOSEARCH_THREADED_TESTS (tests/CMakeLists.txt).
file(GLOB hardware_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The client written from docs/robot-protocol.md is a Python script (standard library only).
find_program(INFOSEARCH_PYTHON3 python3)
if(NOT INFOSEARCH_PYTHON3)
  message(STATUS "python3 not found: hardware_test_protocol_document_client is not built")
  list(FILTER hardware_tests EXCLUDE REGEX "test_protocol_document_client")
endif()
foreach(source ${hardware_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(hardware_${name} SOURCES ${source} LIBS infosearch::hardware LABELS hardware TIMEOUT 300)
  target_include_directories(hardware_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The link tests run small raw-socket robots of their own (link_fixture.h).
  target_link_libraries(hardware_${name} PRIVATE infosearch_asio)
endforeach()
if(TARGET hardware_test_protocol_document_client)
  target_compile_definitions(hardware_test_protocol_document_client PRIVATE
    INFOSEARCH_PYTHON3="${INFOSEARCH_PYTHON3}" INFOSEARCH_PROTOCOL_CLIENT="${CMAKE_CURRENT_SOURCE_DIR}/protocol_client.py")
endif()

# infosearch-ros-bridge on a ROS 1 graph (docs/ros.md), where ROS 1 is installed.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ros/CMakeLists.txt)
  add_subdirectory(ros)
endif()
