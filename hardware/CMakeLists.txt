# Robot side: OpenCV tracking and calibration, robot-link transports, the safety guard. No Qt, no MuJoCo.
file(GLOB INFOSEARCH_HARDWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
infosearch_library(hardware
  SOURCES ${INFOSEARCH_HARDWARE_SOURCES}
  PUBLIC_LIBS infosearch::core OpenCV::core OpenCV::imgproc OpenCV::calib3d OpenCV::imgcodecs)
