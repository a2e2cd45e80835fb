# One QTest executable per tests/hardware/test_*.cpp. The tests that run the robot link over loopback start threads
# of ours (the link's and the bridge server's) and are listed in INFOSEARCH_THREADED_TESTS (tests/CMakeLists.txt).
file(GLOB hardware_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${hardware_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(hardware_${name} SOURCES ${source} LIBS infosearch::hardware LABELS hardware TIMEOUT 300)
  target_include_directories(hardware_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The link tests run small raw-socket robots of their own (link_fixture.h).
  target_compile_definitions(hardware_${name} PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
endforeach()
