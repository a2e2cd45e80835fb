# Sweeps, Slurm and reports (docs/sweeps.md): the plan and its local and Slurm runners, run summaries, the report's
# tables and figures, outcome tables, and the environments a session names (errors as UsageError). Between core/sim
# and the app: infosearch-cli's verbs call it, the GUI uses its ErrorMap; it knows no GUI (app/gui). The figures draw
# with the widgets library on Qt's offscreen platform.
file(GLOB INFOSEARCH_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB INFOSEARCH_EXPERIMENTS_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/include/infosearch/experiments/*.h)
infosearch_library(experiments
  SOURCES ${INFOSEARCH_EXPERIMENTS_SOURCES} ${INFOSEARCH_EXPERIMENTS_HEADERS}
  PUBLIC_LIBS infosearch::core infosearch::sim infosearch::hardware infosearch::session_environments
    infosearch::widgets Qt6::Core Qt6::Gui Qt6::Widgets)
# json, which most sources parse through core's headers, once (docs/ARCHITECTURE.md "Build helpers").
target_precompile_headers(infosearch_experiments PRIVATE <nlohmann/json.hpp>)
