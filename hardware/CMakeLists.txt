# Robot side: OpenCV tracking and calibration, robot-link transports, the safety guard. No Qt, no MuJoCo.
find_package(Threads REQUIRED)

# Standalone Asio (libasio-dev, header-only) for the robot protocol's network code, in src/ and in the tests' raw
# socket robots. Under TSan GCC warns that Asio's std::atomic_thread_fence is not instrumented (-Wtsan); Asio's
# handler queue is mutex-protected, which TSan does see, so the warning is silenced rather than failing -Werror.
add_library(infosearch_asio INTERFACE)
target_compile_definitions(infosearch_asio INTERFACE ASIO_STANDALONE ASIO_NO_DEPRECATED)
if(INFOSEARCH_SANITIZE STREQUAL "thread" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang has no -Wtsan
  target_compile_options(infosearch_asio INTERFACE -Wno-tsan)
endif()

# Camera frames are PNG or JPEG files (docs/robot-protocol.md "Messages"), coded on libpng and libjpeg(-turbo)
# directly rather than through OpenCV's imgcodecs, whose dependencies (GDAL, GDCM, ...) doubled every process's
# start-up. Private: no public header includes them.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

file(GLOB INFOSEARCH_HARDWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
infosearch_library(hardware
  SOURCES ${INFOSEARCH_HARDWARE_SOURCES}
  PUBLIC_LIBS infosearch::core OpenCV::core OpenCV::imgproc OpenCV::calib3d Threads::Threads
  PRIVATE_LIBS infosearch_asio PNG::PNG JPEG::JPEG)
# jpeglib.h defines macros with common names (LOCAL, GLOBAL, EXTERN, FAR): kept out of the unity batches.
set_source_files_properties(src/image_decoder.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# What most sources parse through the public headers, once (docs/ARCHITECTURE.md "Build helpers").
target_precompile_headers(infosearch_hardware PRIVATE <nlohmann/json.hpp> <opencv2/core.hpp>)

# infosearch-ros-bridge (docs/ros.md), only where ROS 1 is installed.
add_subdirectory(ros)
