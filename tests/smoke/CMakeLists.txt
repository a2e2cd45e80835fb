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
