# Fuzz/property tests (seeded, bounded, in CTest): mutated config.json, session logs, run-trial parameter lines, user
# MuJoCo models and robot-protocol lines. One QTest executable per tests/fuzz/test_fuzz_*.cpp; mutator.h and fuzz_support.h are shared.
set(fuzz_support_dir ${CMAKE_CURRENT_SOURCE_DIR})

foreach(name test_fuzz_config test_fuzz_logs)
  infosearch_add_qtest(fuzz_${name} SOURCES ${name}.cpp LIBS infosearch_core_test_support LABELS fuzz TIMEOUT 600)
  target_include_directories(fuzz_${name} PRIVATE ${fuzz_support_dir} ${PROJECT_SOURCE_DIR}/core/src)
endforeach()

# The CLI's parameter-line parser is compiled in (it is app/cli's own source, not a library; its UsageError is the
# experiments library's), and the executable is fed mutated lines through `run-trial --params -`.
infosearch_add_qtest(fuzz_test_fuzz_params SOURCES test_fuzz_params.cpp ${PROJECT_SOURCE_DIR}/app/cli/verb_parser.cpp
  LIBS infosearch::experiments Qt6::Core nlohmann_json::nlohmann_json LABELS fuzz TIMEOUT 600)
target_include_directories(fuzz_test_fuzz_params PRIVATE ${fuzz_support_dir} ${PROJECT_SOURCE_DIR}/app/cli)
target_compile_definitions(fuzz_test_fuzz_params PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(fuzz_test_fuzz_params infosearch-cli)

infosearch_add_qtest(fuzz_test_fuzz_model SOURCES test_fuzz_model.cpp LIBS infosearch::sim LABELS fuzz TIMEOUT 600)
target_include_directories(fuzz_test_fuzz_model PRIVATE ${fuzz_support_dir})

# The robot protocol's codec, and a BridgeServer fed mutated lines over loopback.
infosearch_add_qtest(fuzz_test_fuzz_protocol SOURCES test_fuzz_protocol.cpp LIBS infosearch::hardware infosearch_asio
  LABELS fuzz TIMEOUT 600)
target_include_directories(fuzz_test_fuzz_protocol PRIVATE ${fuzz_support_dir})

# Real libFuzzer targets, only with -DINFOSEARCH_FUZZ=ON and clang++ (docs in README "Tests").
if(INFOSEARCH_FUZZ)
  add_subdirectory(libfuzzer)
endif()
