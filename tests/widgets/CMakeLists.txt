# One GUI QTest executable per tests/widgets/test_*.cpp, run on the offscreen platform.
file(GLOB widget_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${widget_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(widgets_${name} SOURCES ${source} LIBS infosearch::widgets GUI LABELS widgets)
endforeach()
