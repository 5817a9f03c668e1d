find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PNEUMAP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(pneumap_tests ${PNEUMAP_TEST_SOURCES})
target_link_libraries(pneumap_tests PRIVATE pneumap_study pneumap_reports GTest::gtest_main)
target_compile_definitions(pneumap_tests PRIVATE
  PNEUMAP_BINARY="$<TARGET_FILE:pneumap>"
  PNEUMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PNEUMAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(pneumap_tests pneumap)
gtest_discover_tests(pneumap_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# A real single-node Slurm cluster on this machine (tests/slurm/): needs
# root; exit 77 (skipped) where its daemons cannot start.
add_test(NAME SlurmCluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:pneumap>)
set_tests_properties(SlurmCluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)

# docs/analysis.md's code, run as a user would (tests/docs_analysis_test.py):
# pandas and ParaView's blocks are skipped (exit 77), and said so, where
# those are not installed.
# The Python scripts are skipped (exit 77), and said so, where python3 is
# missing (a minimal Debian has none).
set(PNEUMAP_PYTHON sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python3.sh)
foreach(tool sqlite pandas paraview)
  add_test(NAME DocsAnalysis.${tool}
           COMMAND ${PNEUMAP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_analysis_test.py $<TARGET_FILE:pneumap> ${PROJECT_SOURCE_DIR} ${tool})
  set_tests_properties(DocsAnalysis.${tool} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# index.html opened in headless Chromium from a copy of the report folder
# (tests/report_browser_test.py): its images load, its table has a row per
# run; the screenshot is left at build/tests/report-browser-screenshot.png.
# Skipped (exit 77) without chromium.
add_test(NAME ReportInBrowser
         COMMAND ${PNEUMAP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py $<TARGET_FILE:pneumap>
                 ${CMAKE_CURRENT_BINARY_DIR}/report-browser-screenshot.png)
set_tests_properties(ReportInBrowser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
