# One QTest executable per tests/sim/test_*.cpp (Qt Gui is not linked, so rendering uses OSMesa here;
# test_*_gui.cpp files link Qt Gui and run on the offscreen platform, so rendering uses EGL there).
file(GLOB sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${sim_tests})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "_gui$")
    infosearch_add_qtest(sim_${name} GUI SOURCES ${source} LIBS infosearch::sim Qt6::Gui LABELS sim TIMEOUT 600)
  else()
    infosearch_add_qtest(sim_${name} SOURCES ${source} LIBS infosearch::sim LABELS sim TIMEOUT 600)
  endif()
endforeach()
