# libFuzzer targets (only with -DINFOSEARCH_FUZZ=ON and clang++): not CTest tests; run them by hand, e.g.
#   build-fuzz/tests/fuzz/libfuzzer/fuzz_config_json -max_total_time=60
foreach(name fuzz_config_json fuzz_session_logs)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE infosearch::core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
