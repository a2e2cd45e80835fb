# No AUTOMOC here: each test runs moc on its own source (infosearch_add_qtest, cmake/InfosearchTargets.cmake).
set(CMAKE_UNITY_BUILD OFF) # one source per test executable: nothing to batch
# The tests that run threads of ours (test-set evaluation, the training loop, the GUI worker, the robot link): they get
# the label "threaded" (infosearch_add_qtest), and the CI's TSan stage builds infosearch_threaded_tests and runs
# `ctest -L threaded`.
set(INFOSEARCH_THREADED_TESTS core_test_evaluation core_test_training_loop app_test_gui_main_window app_test_learning_worker
  hardware_test_bridge_server hardware_test_tcp_robot_link hardware_test_robot_environment
  hardware_test_protocol_document_client
  sim_test_robot_sim_bridge app_test_cli_interrupt_estop app_test_learning_worker_views core_test_durable_file)
# Not listed, like the window's tests (docs/ARCHITECTURE.md "Tests"): app_test_operator_dialog and
# app_test_outcome_map_content hand data between threads through Qt's queued calls and QFuture, whose synchronisation
# TSan cannot see in the uninstrumented Qt; they run in the Release and ASan stages.
add_custom_target(infosearch_threaded_tests)
add_subdirectory(smoke)
add_subdirectory(bridge_template)
foreach(area core sim app widgets hardware slurm fuzz crash)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(INFOSEARCH_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

foreach(test ${INFOSEARCH_THREADED_TESTS})
  if(TARGET ${test})
    add_dependencies(infosearch_threaded_tests ${test})
  endif()
endforeach()
if(TARGET app_test_gui_main_window)
  add_dependencies(infosearch_threaded_tests infosearch)
endif()
