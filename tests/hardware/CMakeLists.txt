# One QTest executable per tests/hardware/test_*.cpp; shared helpers (the synthetic camera scene) are header-only.
file(GLOB hardware_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${hardware_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(hardware_${name} SOURCES ${source} LIBS infosearch::hardware LABELS hardware TIMEOUT 300)
endforeach()
