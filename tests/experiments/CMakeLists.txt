# The experiments library's units, without a cluster or a child process: report selection on a hand-written
# summary.csv, and Slurm submission against a scripted cluster (SlurmClient's command runner replaced).
infosearch_add_qtest(experiments_test_report_selection SOURCES test_report_selection.cpp
  LIBS infosearch::experiments LABELS experiments)
infosearch_add_qtest(experiments_test_slurm_submit SOURCES test_slurm_submit.cpp
  LIBS infosearch::experiments nlohmann_json::nlohmann_json LABELS experiments)

# infosearch-cli is command-line handling over the experiments library and knows no GUI: it links no studio
# library (checked here, at configure time) and no source of app/cli includes a header of app/gui (the test).
get_target_property(cli_libs infosearch-cli LINK_LIBRARIES)
if("infosearch::studio" IN_LIST cli_libs OR "infosearch_studio" IN_LIST cli_libs)
  message(FATAL_ERROR "infosearch-cli links the GUI library (infosearch::studio); app/cli must not use app/gui")
endif()
add_test(NAME experiments_test_cli_includes_no_gui
  COMMAND ${CMAKE_COMMAND} -DCLI_DIR=${PROJECT_SOURCE_DIR}/app/cli -DGUI_DIR=${PROJECT_SOURCE_DIR}/app/gui
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_includes_no_gui.cmake)
set_tests_properties(experiments_test_cli_includes_no_gui PROPERTIES LABELS experiments TIMEOUT 60)
