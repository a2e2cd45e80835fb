# End-to-end tests of infosearch-cli: the real executable, run through QProcess.
infosearch_add_qtest(app_test_cli SOURCES test_cli.cpp LIBS Qt6::Gui nlohmann_json::nlohmann_json LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli infosearch-cli)
