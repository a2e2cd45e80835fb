# One QTest executable per tests/core/test_*.cpp; shared helpers (e.g. the analytic striker) live in support/.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(infosearch_core_test_support STATIC ${support_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/README.md)
set_target_properties(infosearch_core_test_support PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(infosearch_core_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(infosearch_core_test_support PUBLIC infosearch::core)
infosearch_set_warnings(infosearch_core_test_support)

file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${core_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(core_${name} SOURCES ${source} LIBS infosearch_core_test_support LABELS core TIMEOUT 600)
endforeach()
