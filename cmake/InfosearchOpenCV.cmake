# Imported targets OpenCV::<module> for the few OpenCV modules we use. Debian's OpenCVConfig.cmake comes only
# with libopencv-dev, which pulls in every module (and their dependencies); the per-module -dev packages ship
# the headers and libraries, which is all we need. Not imgcodecs: PNG and JPEG frames are coded on libpng and libjpeg
# (hardware/CMakeLists.txt).
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc calib3d)
  find_library(OpenCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(OpenCV::${module} SHARED IMPORTED)
  set_target_properties(OpenCV::${module} PROPERTIES
    IMPORTED_LOCATION ${OpenCV_${module}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIR})
endforeach()
