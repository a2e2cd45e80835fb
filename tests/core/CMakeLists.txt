# One QTest executable per tests/core/test_*.cpp; shared helpers (e.g. the analytic striker) are header-only in
# support/.
add_library(infosearch_core_test_support INTERFACE)
target_include_directories(infosearch_core_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(infosearch_core_test_support INTERFACE infosearch::core)

file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${core_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(core_${name} SOURCES ${source} LIBS infosearch_core_test_support LABELS core TIMEOUT 600)
endforeach()
# The GP oracle checks KernelFormula's batch path, which is private to core/src.
target_include_directories(core_test_gp_oracle PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The recomputed-rows test checks the UIDF field's threads, which is private to core/src.
target_include_directories(core_test_grid_gp_rows PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The parallel passes' test runs the UIDF field on 1, 2 and 3 threads; the field is private to core/src.
target_include_directories(core_test_parallel_passes PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The kernel row table's test checks KernelRowTable and KernelRowSum, which are private to core/src.
target_include_directories(core_test_kernel_row_table PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The fused passes' test runs the UIDF field on 1, 2 and 3 threads; the field is private to core/src.
target_include_directories(core_test_fused_passes PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The fused last levels' test compares KernelRowSum's two product paths, which are private to core/src.
target_include_directories(core_test_kernel_row_sum_fused PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
