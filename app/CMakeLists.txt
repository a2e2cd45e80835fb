infosearch_executable(infosearch-cli
  SOURCES cli/main.cpp cli/cli_demo.cpp
  LIBS infosearch::core infosearch::sim Qt6::Core)
target_compile_definitions(infosearch-cli PRIVATE
  INFOSEARCH_VERSION="${PROJECT_VERSION}"
  INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}")
install(TARGETS infosearch-cli RUNTIME DESTINATION bin)
