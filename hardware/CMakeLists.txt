# Robot side: OpenCV tracking and calibration, robot-link transports, the safety guard. No Qt, no MuJoCo.
# The robot protocol's network code uses standalone Asio (libasio-dev, header-only), only in src/.
find_package(Threads REQUIRED)
file(GLOB INFOSEARCH_HARDWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
infosearch_library(hardware
  SOURCES ${INFOSEARCH_HARDWARE_SOURCES}
  PUBLIC_LIBS infosearch::core OpenCV::core OpenCV::imgproc OpenCV::calib3d OpenCV::imgcodecs Threads::Threads)
target_compile_definitions(infosearch_hardware PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
