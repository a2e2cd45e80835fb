# infosearch-cli links Qt Gui only for QImage (PNG export); rendering therefore runs on EGL surfaceless there.
file(GLOB INFOSEARCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
infosearch_executable(infosearch-cli
  SOURCES ${INFOSEARCH_CLI_SOURCES}
  LIBS infosearch::core infosearch::sim Qt6::Core Qt6::Gui)
target_compile_definitions(infosearch-cli PRIVATE
  INFOSEARCH_VERSION="${PROJECT_VERSION}"
  INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}")
install(TARGETS infosearch-cli RUNTIME DESTINATION bin)
