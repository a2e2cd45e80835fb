# infosearch-cli: the verbs (app/cli: flags → the experiments library and core → output). `render` draws with MuJoCo
# on EGL surfaceless; `export` draws the GUI's panels (widgets::PanelContent in a widgets::HeatmapView /
# LearningCurveChart) on Qt's offscreen platform. It links no GUI library (app/gui).
file(GLOB INFOSEARCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
infosearch_executable(infosearch-cli
  SOURCES ${INFOSEARCH_CLI_SOURCES}
  LIBS infosearch::experiments infosearch::core infosearch::sim infosearch::hardware infosearch::session_environments
    infosearch::widgets Qt6::Core Qt6::Gui Qt6::Widgets)
target_compile_definitions(infosearch-cli PRIVATE
  INFOSEARCH_VERSION="${PROJECT_VERSION}"
  INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}")
# json, which most of the CLI's sources parse through core's headers, once (docs/ARCHITECTURE.md "Build helpers"). No
# Qt header: it would define Qt's keywords (signals, slots, emit) in the sources that use none of Qt.
target_precompile_headers(infosearch-cli PRIVATE <nlohmann/json.hpp>)
install(TARGETS infosearch-cli RUNTIME DESTINATION bin)

# The desktop application: its classes in a static library (the GUI tests link it), a thin main().
file(GLOB INFOSEARCH_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
list(FILTER INFOSEARCH_STUDIO_SOURCES EXCLUDE REGEX ".*/gui/main\\.cpp$")
add_library(infosearch_studio STATIC ${INFOSEARCH_STUDIO_SOURCES})
add_library(infosearch::studio ALIAS infosearch_studio)
target_include_directories(infosearch_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
target_link_libraries(infosearch_studio PUBLIC infosearch::core infosearch::sim infosearch::session_environments infosearch::widgets
  infosearch::experiments Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent)
set_target_properties(infosearch_studio PROPERTIES AUTOMOC ON)
target_precompile_headers(infosearch_studio PRIVATE <nlohmann/json.hpp> <QWidget> <QPainter>)
infosearch_set_warnings(infosearch_studio)
infosearch_set_sanitizers(infosearch_studio)
target_compile_definitions(infosearch_studio PUBLIC INFOSEARCH_VERSION="${PROJECT_VERSION}")

infosearch_executable(infosearch SOURCES gui/main.cpp LIBS infosearch::studio)
install(TARGETS infosearch RUNTIME DESTINATION bin)

# infosearch-robot-sim: the simulated bimanual robot served over the robot protocol (docs/robot-sim.md). No Qt, so the
# head camera renders with OSMesa. Its classes are a static library so tests/sim can serve the scene in-process.
file(GLOB INFOSEARCH_ROBOT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robot_sim/*.cpp)
list(FILTER INFOSEARCH_ROBOT_SIM_SOURCES EXCLUDE REGEX ".*/robot_sim/main\\.cpp$")
add_library(infosearch_robot_sim STATIC ${INFOSEARCH_ROBOT_SIM_SOURCES})
target_include_directories(infosearch_robot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/robot_sim)
target_link_libraries(infosearch_robot_sim PUBLIC infosearch::sim infosearch::hardware)
infosearch_set_warnings(infosearch_robot_sim)
infosearch_set_sanitizers(infosearch_robot_sim)
infosearch_executable(infosearch-robot-sim SOURCES robot_sim/main.cpp LIBS infosearch_robot_sim)
install(TARGETS infosearch-robot-sim RUNTIME DESTINATION bin)
