file(GLOB INFOSEARCH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# libOSMesa is opened with dlopen by the first OSMesa context (sim/src/osmesa_library.cpp), never linked: only its
# headers are used, so processes that never render do not load it and libLLVM (docs/ARCHITECTURE.md "Rendering").
infosearch_library(sim
  SOURCES ${INFOSEARCH_SIM_SOURCES}
  PUBLIC_LIBS infosearch::core mujoco::mujoco
  PRIVATE_LIBS ${CMAKE_DL_LIBS})
target_include_directories(infosearch_sim PRIVATE ${EGL_INCLUDE_DIR}
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
# Where the shipped models are in a build tree (EnvironmentFactory::modelDirectory).
target_compile_definitions(infosearch_sim PRIVATE INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}")
