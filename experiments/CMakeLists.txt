# Sweeps, Slurm and reports (docs/sweeps.md): the plan and its local and Slurm runners, run summaries, the report's
# tables and figures, outcome tables. Between core/sim and the app: infosearch-cli's verbs call it; it knows no GUI.
file(GLOB INFOSEARCH_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB INFOSEARCH_EXPERIMENTS_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/include/infosearch/experiments/*.h)
infosearch_library(experiments
  SOURCES ${INFOSEARCH_EXPERIMENTS_SOURCES} ${INFOSEARCH_EXPERIMENTS_HEADERS}
  PUBLIC_LIBS infosearch::core)
