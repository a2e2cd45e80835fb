# End-to-end tests of infosearch-cli: the real executable, run through QProcess.
infosearch_add_qtest(app_test_cli SOURCES test_cli.cpp LIBS Qt6::Gui nlohmann_json::nlohmann_json LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli infosearch-cli)

# The desktop application, headless (offscreen platform): its main window and worker, in process.
file(GLOB gui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_gui_*.cpp)
foreach(source ${gui_tests})
  get_filename_component(name ${source} NAME_WE)
  infosearch_add_qtest(app_${name} GUI SOURCES ${source} LIBS infosearch::studio LABELS app TIMEOUT 600)
  target_compile_definitions(app_${name} PRIVATE INFOSEARCH_GUI="$<TARGET_FILE:infosearch>")
  add_dependencies(app_${name} infosearch)
endforeach()

# infosearch-cli export drawing panels and charts (PNG / SVG); links the studio library to check the pixels against
# a HeatmapView laid out like the CLI's.
infosearch_add_qtest(app_test_cli_export_images SOURCES test_cli_export_images.cpp
  LIBS infosearch::studio Qt6::Gui Qt6::Widgets GUI LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli_export_images PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_export_images infosearch-cli)

# infosearch-cli sweep / sweep-run / sweep-summary on a small reacher2 grid, including a sweep killed part-way.
infosearch_add_qtest(app_test_cli_sweep SOURCES test_cli_sweep.cpp LIBS nlohmann_json::nlohmann_json LABELS app
  TIMEOUT 900)
target_compile_definitions(app_test_cli_sweep PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_sweep infosearch-cli)

# infosearch-cli report on a small sweep directory the test makes; links the widgets to check the figures' pixels.
infosearch_add_qtest(app_test_cli_report SOURCES test_cli_report.cpp
  LIBS infosearch::widgets Qt6::Gui Qt6::Widgets GUI LABELS app TIMEOUT 900)
target_compile_definitions(app_test_cli_report PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_report infosearch-cli)

# The report's statistics (bootstrap intervals, early trials) and summary.csv's two formats (the experiments library).
infosearch_add_qtest(app_test_bootstrap_interval SOURCES test_bootstrap_interval.cpp LIBS infosearch::experiments
  LABELS app)

# Damaged session files, test sets and outcome tables: the exact one-line message each gets.
infosearch_add_qtest(app_test_cli_bad_files SOURCES test_cli_bad_files.cpp LIBS Qt6::Core nlohmann_json::nlohmann_json
  LABELS app TIMEOUT 600)
target_compile_definitions(app_test_cli_bad_files PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_bad_files infosearch-cli)

# render's pixels and test-target's numbers against independent computations (links sim for the camera model).
infosearch_add_qtest(app_test_cli_trial_outputs SOURCES test_cli_trial_outputs.cpp LIBS infosearch::sim Qt6::Gui
  LABELS app TIMEOUT 600)
target_compile_definitions(app_test_cli_trial_outputs PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_trial_outputs infosearch-cli)

# infosearch-cli calibrate / track on synthetic camera images drawn with OpenCV (the hardware tests' scene).
infosearch_add_qtest(app_test_cli_vision SOURCES test_cli_vision.cpp LIBS infosearch::hardware nlohmann_json::nlohmann_json
  LABELS app)
target_compile_definitions(app_test_cli_vision PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_cli_vision infosearch-cli)

# The robot end to end: infosearch-cli against infosearch-robot-sim over loopback (link, guard, tracker, faults).
infosearch_add_qtest(app_test_cli_robot SOURCES test_cli_robot.cpp LIBS nlohmann_json::nlohmann_json LABELS app
  TIMEOUT 900)
target_compile_definitions(app_test_cli_robot PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_ROBOT_SIM="$<TARGET_FILE:infosearch-robot-sim>")
add_dependencies(app_test_cli_robot infosearch-cli infosearch-robot-sim)

# Ctrl-C as an e-stop at seeded instants: the CLI's InterruptGuard (compiled in) around the training loop against an
# in-process real-time simulated bridge, 100 times; then infosearch-cli against infosearch-robot-sim --real-time.
infosearch_add_qtest(app_test_cli_interrupt_estop
  SOURCES test_cli_interrupt_estop.cpp ${PROJECT_SOURCE_DIR}/app/cli/interrupt_guard.cpp
  LIBS infosearch::session_environments infosearch_robot_sim nlohmann_json::nlohmann_json LABELS app TIMEOUT 600)
target_include_directories(app_test_cli_interrupt_estop PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
target_compile_definitions(app_test_cli_interrupt_estop PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_ROBOT_SIM="$<TARGET_FILE:infosearch-robot-sim>")
add_dependencies(app_test_cli_interrupt_estop infosearch-cli infosearch-robot-sim)

# The robot's parts of the desktop application (new-session fields, link status, E-stop, the operator's dialog)
# against infosearch-robot-sim, calibrated with infosearch-cli calibrate.
target_compile_definitions(app_test_gui_robot PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_ROBOT_SIM="$<TARGET_FILE:infosearch-robot-sim>")
target_link_libraries(app_test_gui_robot PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(app_test_gui_robot infosearch-cli infosearch-robot-sim)

# Link loss under the window's worker: infosearch-robot-sim killed and restarted on its port (the link-loss dialog,
# Reconnect, an evaluation cut short).
target_compile_definitions(app_test_gui_link_loss PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_ROBOT_SIM="$<TARGET_FILE:infosearch-robot-sim>")
target_link_libraries(app_test_gui_link_loss PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(app_test_gui_link_loss infosearch-cli infosearch-robot-sim)

# The learning worker on its own thread without the window, its thread-safe members called throughout; in the
# TSan stage too, its queued calls made through post_order_application (README "Tests").
infosearch_add_qtest(app_test_learning_worker GUI SOURCES test_learning_worker.cpp
  LIBS infosearch::studio LABELS app TIMEOUT 600)
# What the worker shows and offers (a damaged session's repair, scrub frames, real-time captions, an operator's
# aborted test set, transfer targets, trial counts), on its own thread as above; in the TSan stage too.
infosearch_add_qtest(app_test_learning_worker_views GUI SOURCES test_learning_worker_views.cpp
  LIBS infosearch::studio LABELS app TIMEOUT 600)

# TargetReach: the reachable range of a session's targets from its test set and outcome table, and the arena's region
# of interest (its sources alone, without the rest of the studio library).
infosearch_add_qtest(app_test_target_reach SOURCES test_target_reach.cpp ${PROJECT_SOURCE_DIR}/app/gui/target_reach.cpp
  ${PROJECT_SOURCE_DIR}/app/gui/session_test_set.cpp ${PROJECT_SOURCE_DIR}/app/gui/scene_arena_geometry.cpp
  LIBS infosearch::core infosearch::sim Qt6::Core LABELS app)
target_include_directories(app_test_target_reach PRIVATE ${PROJECT_SOURCE_DIR}/app/gui)

# Sessions recorded before the study changed the learner (legacy_sessions/README.md): loaded, read back and
# relearned trial for trial by today's infosearch-cli.
infosearch_add_qtest(app_test_cli_legacy_sessions SOURCES test_cli_legacy_sessions.cpp
  LIBS nlohmann_json::nlohmann_json LABELS app TIMEOUT 600)
target_compile_definitions(app_test_cli_legacy_sessions PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_LEGACY_SESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/legacy_sessions")
add_dependencies(app_test_cli_legacy_sessions infosearch-cli)

# The default session (scripts/run's headless job, the GUI's --new-default): studio-2link, whose selection function
# is non-constant after trial 5 with no degenerate pick; a session naming no profile is studio, one recording none
# stays reference.
infosearch_add_qtest(app_test_default_session SOURCES test_default_session.cpp
  LIBS infosearch::core nlohmann_json::nlohmann_json LABELS app TIMEOUT 300)
target_compile_definitions(app_test_default_session PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>"
  INFOSEARCH_GUI="$<TARGET_FILE:infosearch>" INFOSEARCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_test_default_session infosearch-cli infosearch)

# The outcome map's content (predictions = invertSnapshot, achieved = the evaluation's rows) and its background
# requester; prints the build time on a 150 × 150 learner and a 1000 × 1000 grid.
infosearch_add_qtest(app_test_outcome_map_content GUI SOURCES test_outcome_map_content.cpp
  LIBS infosearch::studio LABELS app TIMEOUT 600)

# File ▸ New driven with QTest keys and clicks: every problem found before it closes, shown once, the fields kept.
infosearch_add_qtest(app_test_new_session_dialog GUI SOURCES test_new_session_dialog.cpp LIBS infosearch::studio
  LABELS app)

# The operator's question: titled "target k of n", θ refused as typed, not modal, withdrawn by Stop and by closing,
# "Abort run" ending a test set (a worker thread asks, as the learning worker does).
infosearch_add_qtest(app_test_operator_dialog GUI SOURCES test_operator_dialog.cpp LIBS infosearch::studio LABELS app)

# The real window on xcb (test_gui_xcb.cpp runs itself again under xvfb-run): it starts infosearch, quits it with
# Ctrl+Q through xdotool and resumes the session it leaves with infosearch-cli.
target_compile_definitions(app_test_gui_xcb PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_gui_xcb infosearch-cli)

# A preset means one thing to every verb: `train --preset`, `sweep --preset` and File ▸ New give each preset's
# byte-identical learner config (the real infosearch-cli and the dialog, offscreen).
infosearch_add_qtest(app_test_preset_configs GUI SOURCES test_preset_configs.cpp
  LIBS infosearch::studio nlohmann_json::nlohmann_json LABELS app TIMEOUT 600)
target_compile_definitions(app_test_preset_configs PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_preset_configs infosearch-cli)

# scripts/reevaluate-sweep on a small recorded sweep: rows re-read under the runs' own options equal the recorded
# ones, under another option each equals what `evaluate --set` says, and `report` reads the result.
add_test(NAME app_test_reevaluate_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reevaluate_sweep.sh
         $<TARGET_FILE:infosearch-cli> ${PROJECT_SOURCE_DIR}/scripts/reevaluate-sweep)
set_tests_properties(app_test_reevaluate_sweep PROPERTIES LABELS app TIMEOUT 600)

# Opening through snapshot.bin: its last case trains with infosearch-cli (the cache the CLI writes, the worker uses).
target_compile_definitions(app_test_gui_snapshot_cache PRIVATE INFOSEARCH_CLI="$<TARGET_FILE:infosearch-cli>")
add_dependencies(app_test_gui_snapshot_cache infosearch-cli)
