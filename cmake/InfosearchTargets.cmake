# Per-target build settings, applied by small functions rather than directory-wide flags.

function(infosearch_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # In a unity batch each source is #included, so GCC takes a class in a .cpp for a header's class and warns when
  # it holds a type of the source's anonymous namespace (GridGp::State, Session::State), which is right for a .cpp.
  # Clang has no such warning (and -Werror rejects an unknown -Wno- option): GCC only.
  get_target_property(unity ${target} UNITY_BUILD)
  if(unity AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
  if(INFOSEARCH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# INFOSEARCH_SANITIZE: "address" = ASan + UBSan, undefined behaviour fatal (-fno-sanitize-recover=all) so a test
# that hits it fails; "thread" = TSan. -O1 keeps the suite fast enough for CI; -g1 (line tables only) still gives
# stacks with file:line at a fraction of full debug info's compile time. ON is taken as "address".
# UBSan without null, alignment and object-size: ASan already reports what the first and the last would (a null
# dereference is an ASan SEGV report, an out-of-bounds access ASan's own); the three were about a fifth of an
# instrumented unity batch's compile with either compiler (docs/build-notes.md, 2026-12-25). Misaligned accesses, the
# one real loss, do not fault on x86. vptr stays: it cost under 5 % there.
if(INFOSEARCH_SANITIZE STREQUAL "address" OR INFOSEARCH_SANITIZE STREQUAL "ON")
  set(INFOSEARCH_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=null,alignment,object-size
    -fno-sanitize-recover=all)
elseif(INFOSEARCH_SANITIZE STREQUAL "thread")
  set(INFOSEARCH_SANITIZE_FLAGS -fsanitize=thread)
elseif(INFOSEARCH_SANITIZE AND NOT INFOSEARCH_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "INFOSEARCH_SANITIZE: expected address, thread or empty, got '${INFOSEARCH_SANITIZE}'")
endif()

# Every test (and every process it starts: QProcess inherits the environment) reads the suppression files of
# tests/sanitizers/, which list only other projects' leaks and races, each with a reason.
# die_after_fork=0: tests start the executables under test with QProcess from a process that has threads; the
# child only execs. INFOSEARCH_UNDER_SANITIZER=1 lets the few tests whose references are slow at -O1 with
# instrumentation do less there (core_test_grid_gp solves its dense reference after fewer of the additions); the
# Release stage never sets it.
set(INFOSEARCH_SANITIZER_DIR ${CMAKE_CURRENT_LIST_DIR}/../tests/sanitizers)
if(INFOSEARCH_SANITIZE_FLAGS)
  set(INFOSEARCH_SANITIZER_TEST_ENV
    "INFOSEARCH_UNDER_SANITIZER=1"
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0"
    "LSAN_OPTIONS=suppressions=${INFOSEARCH_SANITIZER_DIR}/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=${INFOSEARCH_SANITIZER_DIR}/ubsan.supp"
    "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:die_after_fork=0:suppressions=${INFOSEARCH_SANITIZER_DIR}/tsan.supp")
endif()

# INFOSEARCH_FUZZ (clang only): every target gets libFuzzer's coverage instrumentation and ASan, so the fuzz targets
# in tests/fuzz/libfuzzer are guided through our code.
if(INFOSEARCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INFOSEARCH_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT INFOSEARCH_SANITIZE_FLAGS)
    set(INFOSEARCH_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  endif()
  list(APPEND INFOSEARCH_SANITIZE_FLAGS -fsanitize=fuzzer-no-link)
endif()

function(infosearch_set_sanitizers target)
  if(INFOSEARCH_SANITIZE_FLAGS)
    target_compile_options(${target} PRIVATE ${INFOSEARCH_SANITIZE_FLAGS} -O1 -g1 -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE ${INFOSEARCH_SANITIZE_FLAGS})
  endif()
endfunction()

# infosearch_library(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Creates infosearch_<name> with alias infosearch::<name> and include/ as its public include root.
function(infosearch_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(infosearch_${name} STATIC ${ARG_SOURCES})
  add_library(infosearch::${name} ALIAS infosearch_${name})
  target_include_directories(infosearch_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(infosearch_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(infosearch_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  infosearch_set_warnings(infosearch_${name})
  infosearch_set_sanitizers(infosearch_${name})
endfunction()

# infosearch_executable(<name> SOURCES ... LIBS ...)
function(infosearch_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  infosearch_set_warnings(${name})
  infosearch_set_sanitizers(${name})
endfunction()

# The tests' precompiled QtTest. Every test includes <QtTest>, whose module header is all of QtCore (and with
# QT_GUI_LIB or QT_WIDGETS_LIB, which it tests for, QtGui's and QtWidgets' test parts): parsing it was most of each
# test's compile time. It is compiled once per flavour (core, gui, widgets: which of Qt6::Gui and Qt6::Widgets a test
# links) by a small donor target, and every test of that flavour reuses it (REUSE_FROM). GCC takes a precompiled
# header only if each macro it tests is defined as when it was compiled, and -Winvalid-pch (CMake's default) says when
# it is not, which INFOSEARCH_WERROR makes an error. Qt6::Test defines QT_TESTCASE_BUILDDIR and QT_TESTCASE_SOURCEDIR
# per directory, for QFINDTESTDATA only, which no test uses: undefined for every test (QtTest then uses its own
# defaults), one header serves all directories. -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without, so that each
# test's own includes are checked.
# _infosearch_test_flags: the flags every test and every donor share (the macros above and the Release tests'
# optimisation level below), since a donor's header serves only tests compiled with the same ones.
function(_infosearch_test_flags target)
  target_compile_options(${target} PRIVATE -UQT_TESTCASE_BUILDDIR -UQT_TESTCASE_SOURCEDIR)
  # A Release test's own code is the harness around the libraries' calls, which keep -O3: -O1 compiles it in about
  # two thirds of the time (most of a test's compile is optimisation and code generation of its templates). GCC 12 at
  # -O1 takes std::string's inlined copies for out-of-bounds writes (false positives in libstdc++'s
  # char_traits; -Warray-bounds and -Wstringop-overflow); the ASan stage checks the tests' bounds at run time instead.
  # Clang does not warn there (and has no -Wstringop-overflow): the two are GCC's only.
  target_compile_options(${target} PRIVATE "$<$<CONFIG:Release>:-O1>")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE "$<$<CONFIG:Release>:-Wno-array-bounds;-Wno-stringop-overflow>")
  endif()
  # Under a sanitizer the tests' own code is compiled at -Og rather than the libraries' -O1 (the later option wins):
  # the instrumented test sources were about half of the ASan build, and -Og compiled them in about 40% less time.
  if(INFOSEARCH_SANITIZE_FLAGS)
    target_compile_options(${target} PRIVATE -Og)
  endif()
  # Under ASan + UBSan the tests' own sources get ASan only: UBSan's checks were about a quarter of each instrumented
  # test's compile (docs/build-notes.md), and what UBSan is for, the arithmetic and casts of the product's code,
  # stays checked in the libraries' sources. Memory errors in the tests' code are still caught.
  if(INFOSEARCH_SANITIZE_FLAGS MATCHES "undefined")
    target_compile_options(${target} PRIVATE -fno-sanitize=undefined)
  endif()
endfunction()

# Sets <out> to core, gui or widgets: the Qt modules among <libs> and what they link, transitively.
function(_infosearch_qt_flavour out)
  set(todo ${ARGN})
  set(seen "")
  set(flavour core)
  while(todo)
    list(POP_FRONT todo lib)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
    if(NOT TARGET "${lib}" OR lib IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${lib})
    get_target_property(aliased ${lib} ALIASED_TARGET)
    if(aliased)
      list(APPEND todo ${aliased})
      continue()
    endif()
    if(lib STREQUAL "Qt6::Widgets")
      set(flavour widgets)
    elseif(lib STREQUAL "Qt6::Gui" AND flavour STREQUAL "core")
      set(flavour gui)
    endif()
    get_target_property(deps ${lib} INTERFACE_LINK_LIBRARIES)
    if(deps)
      list(APPEND todo ${deps})
    endif()
  endwhile()
  set(${out} ${flavour} PARENT_SCOPE)
endfunction()

# Sets <out> to the donor target holding the precompiled QtTest of <flavour>, made the first time it is asked for.
function(_infosearch_test_pch_donor flavour out)
  set(donor infosearch_test_pch_${flavour})
  if(NOT TARGET ${donor})
    set(source ${CMAKE_BINARY_DIR}/infosearch_test_pch.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "// The tests' precompiled QtTest is compiled with this (cmake/InfosearchTargets.cmake).\n")
    add_library(${donor} OBJECT ${source})
    set(modules Qt6::Test)
    if(flavour STREQUAL "gui")
      list(APPEND modules Qt6::Gui)
    elseif(flavour STREQUAL "widgets")
      list(APPEND modules Qt6::Widgets)
    endif()
    target_link_libraries(${donor} PRIVATE ${modules})
    infosearch_set_warnings(${donor})
    infosearch_set_sanitizers(${donor})
    _infosearch_test_flags(${donor})
    target_precompile_headers(${donor} PRIVATE <QtTest/QtTest> <nlohmann/json.hpp>)
    target_link_libraries(${donor} PRIVATE nlohmann_json::nlohmann_json)
  endif()
  set(${out} ${donor} PARENT_SCOPE)
endfunction()

# The test's moc: its QObject class and slots live in its own (first) source, which ends with #include
# "<source>.moc". moc needs neither include paths nor the compiler's predefined macros for that, so it runs directly
# on the one file (about 10 ms) instead of through AUTOMOC (about 1.8 s per target and build: a CMake process that
# scans the target's dependencies through every Qt header it includes).
function(_infosearch_test_moc target source)
  get_filename_component(path ${source} ABSOLUTE)
  get_filename_component(base ${source} NAME_WE)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_moc)
  file(MAKE_DIRECTORY ${dir})  # moc does not make it, nor do Makefiles (Ninja does)
  set(defines $<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>)
  add_custom_command(OUTPUT ${dir}/${base}.moc
    COMMAND Qt6::moc "$<$<BOOL:${defines}>:-D$<JOIN:${defines},;-D>>" ${path} -o ${dir}/${base}.moc
    DEPENDS ${path} Qt6::moc
    COMMENT "moc ${base}.cpp" COMMAND_EXPAND_LISTS VERBATIM)
  target_sources(${target} PRIVATE ${dir}/${base}.moc)
  target_include_directories(${target} PRIVATE ${dir})
endfunction()

# Gives test <name> its COST from INFOSEARCH_TEST_COSTS (tests/CMakeLists.txt: name, seconds, name, seconds, ...).
# CTest starts the costliest tests first when it has no timings of its own yet (a fresh clone), so a long test does
# not start last while the other jobs have nothing left to run.
function(infosearch_set_test_cost name)
  list(FIND INFOSEARCH_TEST_COSTS ${name} at)
  if(at GREATER_EQUAL 0)
    math(EXPR at "${at} + 1")
    list(GET INFOSEARCH_TEST_COSTS ${at} seconds)
    set_tests_properties(${name} PROPERTIES COST ${seconds})
  endif()
endfunction()

# infosearch_add_qtest(<name> SOURCES ... LIBS ... [GUI] [LABELS ...] [TIMEOUT s])
# One QTest executable registered with CTest. GUI tests run on the offscreen platform; every test knows
# where resources/ is through INFOSEARCH_RESOURCE_DIR.
function(infosearch_add_qtest name)
  cmake_parse_arguments(ARG "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  list(GET ARG_SOURCES 0 test_source)
  _infosearch_test_moc(${name} ${test_source})
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    INFOSEARCH_RESOURCE_DIR="${INFOSEARCH_RESOURCE_DIR}"
    INFOSEARCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  infosearch_set_warnings(${name})
  infosearch_set_sanitizers(${name})
  _infosearch_test_flags(${name})
  if(NOT CMAKE_DISABLE_PRECOMPILE_HEADERS)
    _infosearch_qt_flavour(flavour Qt6::Test ${ARG_LIBS})
    _infosearch_test_pch_donor(${flavour} donor)
    target_precompile_headers(${name} REUSE_FROM ${donor})
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set(env "INFOSEARCH_RESOURCE_DIR=${INFOSEARCH_RESOURCE_DIR}" ${INFOSEARCH_SANITIZER_TEST_ENV})
  # Settings of a test and of the programs it starts stay in the build tree, never the user's ~/.config (GUI tests
  # also make folders of their own: tests/app/gui_test_support.h).
  list(APPEND env "XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config/${name}")
  if(ARG_GUI)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(name IN_LIST INFOSEARCH_THREADED_TESTS)
    list(APPEND ARG_LABELS threaded)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
  infosearch_set_test_cost(${name})
endfunction()
