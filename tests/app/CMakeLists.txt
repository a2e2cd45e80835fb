# End-to-end tests of infosearch-cli: the real executable, run through QProcess.
infosearch_add_qtest(app_test_cli SOURCES test_cli.cpp LIBS Qt6::Gui nlohmann_json::nlohmann_json LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli infosearch-cli)

# infosearch-cli export drawing panels and charts (PNG / SVG); links the studio library to check the pixels against
# a HeatmapView laid out like the CLI's.
infosearch_add_qtest(app_test_cli_export_images SOURCES test_cli_export_images.cpp
  LIBS infosearch::studio Qt6::Gui Qt6::Widgets GUI LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli_export_images PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_export_images infosearch-cli)
