# Each real dependency proven from our code, headless.
infosearch_add_qtest(test_mujoco_physics SOURCES test_mujoco_physics.cpp LIBS infosearch::sim LABELS smoke)
# Two processes: one without Qt Gui (OSMesa), one with it (EGL surfaceless).
infosearch_add_qtest(test_render_osmesa SOURCES test_render_osmesa.cpp
  LIBS infosearch::sim LABELS smoke)
infosearch_add_qtest(test_render_egl GUI SOURCES test_render_egl.cpp
  LIBS infosearch::sim Qt6::Gui LABELS smoke)
infosearch_add_qtest(test_opencv SOURCES test_opencv.cpp LIBS infosearch::hardware LABELS smoke)
infosearch_add_qtest(test_qt_widget GUI SOURCES test_qt_widget.cpp LIBS infosearch::widgets LABELS smoke)
infosearch_add_qtest(test_eigen SOURCES test_eigen.cpp LIBS Eigen3::Eigen LABELS smoke)

# Every relative link and heading anchor in README.md and docs/*.md points at something that exists; the checker
# first proves itself on a tree with known broken links. Not a build check, so once, in the Release stage.
if(NOT INFOSEARCH_SANITIZE_FLAGS)
  add_test(NAME test_doc_links_checker COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.sh --self-test)
  add_test(NAME test_doc_links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_doc_links_checker test_doc_links PROPERTIES LABELS smoke TIMEOUT 60)
endif()
