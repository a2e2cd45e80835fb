file(GLOB INFOSEARCH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
infosearch_library(sim
  SOURCES ${INFOSEARCH_SIM_SOURCES}
  PUBLIC_LIBS infosearch::core mujoco::mujoco
  PRIVATE_LIBS PkgConfig::OSMESA ${CMAKE_DL_LIBS})
target_include_directories(infosearch_sim PRIVATE ${EGL_INCLUDE_DIR})
# Where the shipped models are in a build tree (EnvironmentFactory::modelDirectory).
target_compile_definitions(infosearch_sim PRIVATE INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}")
