# Every environment a session can name (simulations, the robot, the operator), made alike for the experiments
# library, the CLI and the GUI (docs/ARCHITECTURE.md "environments: session environments"). Below experiments and
# app: it knows core, sim and hardware only.
infosearch_library(session_environments
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/session_environment_factory.cpp
  PUBLIC_LIBS infosearch::core infosearch::sim infosearch::hardware)
