# No AUTOMOC here: each test runs moc on its own source (infosearch_add_qtest, cmake/InfosearchTargets.cmake).
set(CMAKE_UNITY_BUILD OFF) # one source per test executable: nothing to batch
# The tests that run threads of ours (test-set evaluation, the training loop, the GUI worker, the robot link): they get
# the label "threaded" (infosearch_add_qtest), and the CI's TSan stage builds infosearch_threaded_tests and runs
# `ctest -L threaded`.
set(INFOSEARCH_THREADED_TESTS core_test_evaluation core_test_training_loop app_test_gui_main_window app_test_learning_worker
  hardware_test_bridge_server hardware_test_tcp_robot_link hardware_test_robot_environment
  hardware_test_protocol_document_client hardware_test_bridge_server_session
  sim_test_robot_sim_bridge app_test_cli_interrupt_estop app_test_learning_worker_views core_test_durable_file
  core_test_parallel_passes core_test_grid_gp_rows core_test_snapshot_lazy core_test_fused_passes)
# Not listed, like the window's tests (docs/ARCHITECTURE.md "Tests"): app_test_operator_dialog and
# app_test_outcome_map_content hand data between threads through Qt's queued calls and QFuture, whose synchronisation
# TSan cannot see in the uninstrumented Qt; they run in the Release and ASan stages.
add_custom_target(infosearch_threaded_tests)
# The longest tests and about their seconds in the ASan stage (TSan's where longer; Release's for the ROS bridge, which
# runs only there): CTest starts them first, in this order, on a fresh clone (infosearch_set_test_cost); a later run in
# the same build orders by its own timings.
set(INFOSEARCH_TEST_COSTS
  app_test_cli_robot 83 app_test_cli_sweep 71 app_test_learning_worker 62 app_test_gui_robot 56
  app_test_learning_worker_views 47 crash_test_crash_kill_resume 42 app_test_cli_report 38 app_test_cli 34
  slurm_test_sweep_on_cluster 32 app_test_gui_link_loss 29 bridge_template_protocol 25 app_test_gui_xcb 25
  app_test_cli_export_images 24 fuzz_test_fuzz_logs 23 app_test_cli_interrupt_estop 21 crash_test_crash_io_faults 19
  core_test_grid_gp 18 fuzz_test_fuzz_params 18 app_test_gui_main_window 16 sim_test_robot_sim_bridge 15
  app_test_gui_window_states 12 fuzz_test_fuzz_protocol 12 app_test_default_session 11 fuzz_test_fuzz_config 10
  hardware_ros_bridge 31)
add_subdirectory(smoke)
add_subdirectory(bridge_template)
foreach(area core sim app widgets hardware experiments slurm fuzz crash)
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
