# Qt widgets that draw data and images they are handed. No MuJoCo, no robot.
file(GLOB INFOSEARCH_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB INFOSEARCH_WIDGETS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/infosearch/widgets/*.h)
infosearch_library(widgets
  SOURCES ${INFOSEARCH_WIDGETS_SOURCES} ${INFOSEARCH_WIDGETS_HEADERS}
  PUBLIC_LIBS infosearch::core Qt6::Widgets Qt6::Charts Qt6::Svg)
set_target_properties(infosearch_widgets PROPERTIES AUTOMOC ON)
# The Qt headers most sources include, parsed once (docs/ARCHITECTURE.md "Build helpers").
target_precompile_headers(infosearch_widgets PRIVATE <QWidget> <QPainter> <QImage>)
