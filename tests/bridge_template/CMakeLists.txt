# The Python bridge template (hardware/bridge-template/): its protocol against docs/robot-protocol.md, and the real
# learner trained through it. Python unittest files, standard library only, run with -B (no bytecode written next to
# the sources); each test works in a temporary directory of its own.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the bridge template's tests are not registered")
  return()
endif()
set(_bridge_template_env
  "PYTHONDONTWRITEBYTECODE=1"
  "INFOSEARCH_BRIDGE_TEMPLATE=${PROJECT_SOURCE_DIR}/hardware/bridge-template")

# Python against Python: nothing of ours is instrumented, so the sanitizer stages do not run it again.
if(NOT INFOSEARCH_SANITIZE_FLAGS)
add_test(NAME bridge_template_protocol
  COMMAND ${Python3_EXECUTABLE} -B -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}
    -t ${CMAKE_CURRENT_SOURCE_DIR} -p test_bridge_template.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bridge_template_protocol PROPERTIES ENVIRONMENT "${_bridge_template_env}" TIMEOUT 600
  LABELS "hardware;bridge_template")
infosearch_set_test_cost(bridge_template_protocol)
endif()

# infosearch-cli train --env robot through the template for 10 trials (the studio's client of protocol version 2).
add_test(NAME bridge_template_train
  COMMAND ${Python3_EXECUTABLE} -B -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}
    -t ${CMAKE_CURRENT_SOURCE_DIR} -p test_train_through_template.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bridge_template_train PROPERTIES
  ENVIRONMENT "${_bridge_template_env};INFOSEARCH_CLI=$<TARGET_FILE:infosearch-cli>" TIMEOUT 900
  LABELS "app;bridge_template")
