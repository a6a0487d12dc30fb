include(doctest)

# The doctest main, compiled once and linked into every suite.
add_library(repose_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(repose_doctest_main PUBLIC doctest::doctest)

# One executable per suite from tests/<label>/*.cpp; every TEST_CASE becomes its own ctest,
# named "<label>: <case>" and labelled <label>.
function(repose_add_suite label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(test_${label} ${sources})
  target_link_libraries(test_${label} PRIVATE repose_doctest_main ${ARGN})
  target_include_directories(test_${label} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(test_${label} PRIVATE REPOSE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                   REPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  repose_set_warnings(test_${label})
  doctest_discover_tests(test_${label} TEST_PREFIX "${label}: " PROPERTIES LABELS ${label})
endfunction()

repose_add_suite(dem repose::dem)
target_include_directories(test_dem PRIVATE ${PROJECT_SOURCE_DIR}/libdem/src)  # unit tests of libdem's internals
repose_add_suite(doe repose::doe nlohmann_json::nlohmann_json)
repose_add_suite(image repose::image)
# The tools' folders, in process (tools/CMakeLists.txt): each suite links the folder it tests.
repose_add_suite(io repose_tools_io)
repose_add_suite(heap repose_tools_heap)
repose_add_suite(material repose_tools_material)
repose_add_suite(calibrate repose_tools_calibrate)
# The `repose` command line, run as a user runs it (subprocesses), and what its tests share.
repose_add_suite(cli repose_tools_cli repose_tools_calibrate repose_tools_heap repose_tools_material
                 repose_tools_photos repose_tools_io repose_tools_system)
target_compile_definitions(test_cli PRIVATE REPOSE_EXE="$<TARGET_FILE:repose>")
add_dependencies(test_cli repose)

# The install rules and package config work for a downstream project (tests/consumer).
add_test(NAME "install: find_package(repose) from a consumer project"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-check -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
set_tests_properties("install: find_package(repose) from a consumer project" PROPERTIES LABELS install)

# The HTML report in a real browser (scripts/check_report.sh): a small calibration's report.html
# rendered by headless Chromium, failing on a broken layout. Skipped (exit 77, saying so) where
# Chromium is not installed: scripts/install-deps.sh --browser installs it.
add_test(NAME "browser: a calibration's report.html lays out in headless Chromium"
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_report.sh --sample $<TARGET_FILE:repose>)
set_tests_properties("browser: a calibration's report.html lays out in headless Chromium"
  PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 900)
