# Crash tests with real processes: infosearch-cli killed with SIGKILL at seeded random instants and resumed, killed
# while replacing a session, and run under I/O faults (a file-size limit, a read-only directory).
file(GLOB crash_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_crash_*.cpp)
foreach(source ${crash_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(crash_${name} SOURCES ${source} LIBS nlohmann_json::nlohmann_json LABELS crash TIMEOUT 1500)
  target_compile_definitions(crash_${name} PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
  add_dependencies(crash_${name} infosearch-cli)
endforeach()
