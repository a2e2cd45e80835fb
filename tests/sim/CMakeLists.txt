# One QTest executable per tests/sim/test_*.cpp. Qt Gui is not linked, so rendering uses OSMesa there.
# The rendering test is built a second time linking Qt Gui (offscreen platform), where libEGL is loaded and
# rendering must use EGL surfaceless: both backends are tested, each in its own process.
file(GLOB sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${sim_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(sim_${name} SOURCES ${source} LIBS infosearch::sim LABELS sim TIMEOUT 600)
endforeach()
infosearch_add_qtest(sim_test_striker_render_gui GUI SOURCES test_striker_render.cpp
  LIBS infosearch::sim Qt6::Gui LABELS sim TIMEOUT 600)
target_compile_definitions(sim_test_striker_render_gui PRIVATE INFOSEARCH_TEST_WITH_QT_GUI)
# The robot bridge test serves the bimanual scene through infosearch-robot-sim's classes and starts the executable.
if(TARGET sim_test_robot_sim_bridge)
  target_link_libraries(sim_test_robot_sim_bridge PRIVATE infosearch_robot_sim)
  target_compile_definitions(sim_test_robot_sim_bridge PRIVATE
    INFOSEARCH_ROBOT_SIM_EXE="$<TARGET_FILE:infosearch-robot-sim>")
  add_dependencies(sim_test_robot_sim_bridge infosearch-robot-sim)
endif()
# The e-stop race test drives the infosearch-robot-sim executable over raw TCP.
if(TARGET sim_test_robot_sim_estop)
  target_link_libraries(sim_test_robot_sim_estop PRIVATE infosearch::hardware infosearch_asio)
  target_compile_definitions(sim_test_robot_sim_estop PRIVATE INFOSEARCH_ROBOT_SIM_EXE="$<TARGET_FILE:infosearch-robot-sim>")
  add_dependencies(sim_test_robot_sim_estop infosearch-robot-sim)
endif()
# The lazy-OSMesa test reuses the rendering smoke test's frame check.
target_include_directories(sim_test_osmesa_lazy PRIVATE ${PROJECT_SOURCE_DIR}/tests/smoke)
