find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(reference_tests
  reference/analytic_sphere_test.cpp
  reference/conditioning_test.cpp
  reference/intermediates_test.cpp
  reference/lighting_test.cpp
  reference/mesh_test.cpp
  reference/raster_test.cpp
  reference/transforms_test.cpp)
target_link_libraries(reference_tests PRIVATE phongcheck_reference GTest::gtest_main)
phongcheck_compile_options(reference_tests)
gtest_discover_tests(reference_tests TEST_PREFIX "reference.")

add_executable(harness_tests
  validate/golden_test.cpp
  validate/info_log_test.cpp
  validate/glsl_facts_test.cpp
  validate/webgl_names_test.cpp
  validate/complexity_test.cpp
  validate/webgl_limits_test.cpp
  validate/hidden_locals_test.cpp
  validate/unset_locals_test.cpp
  validate/webgl_text_test.cpp
  init/discover_test.cpp
  diagnose/undefined_ops_test.cpp
  diagnose/term_fit_test.cpp
  source/script_extract_test.cpp
  core/clean_text_test.cpp
  core/sha256_test.cpp
  core/text_diff_test.cpp
  core/resident_memory_test.cpp
  report/html_report_test.cpp
  report/versions_report_test.cpp
  report/class_report_test.cpp
  report/ci_annotations_test.cpp
  grade/course_points_test.cpp
  grade/result_cache_test.cpp
  report/output_file_test.cpp
  report/golden_report_test.cpp
  bind/binding_test.cpp
  compare/compare_test.cpp
  pipeline/check_step_test.cpp
  pipeline/reference_prefetch_test.cpp
  pipeline/served_references_test.cpp
  worker/job_message_test.cpp
  ladder/discriminability_test.cpp)
target_link_libraries(harness_tests PRIVATE phongcheck_glslang GTest::gtest_main)
target_compile_definitions(harness_tests PRIVATE
  PHONGCHECK_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
phongcheck_compile_options(harness_tests)
gtest_discover_tests(harness_tests TEST_PREFIX "harness.")

add_executable(e2e_tests e2e/e2e_test.cpp)
target_link_libraries(e2e_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus pugixml::pugixml)
target_include_directories(e2e_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(e2e_tests PRIVATE
  PHONGCHECK_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders"
  PHONGCHECK_BINARY="$<TARGET_FILE:phongcheck>")
add_dependencies(e2e_tests phongcheck)
phongcheck_compile_options(e2e_tests)
# The cases are listed when the test binary starts: a new case folder
# rebuilds it (the glob is re-read at build time), so its test is discovered.
file(GLOB e2e_case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cases/*/case.toml)
set_property(SOURCE e2e/e2e_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${e2e_case_files})
gtest_discover_tests(e2e_tests TEST_PREFIX "e2e.")

# The mutation test: named `mutation` in CTest, as the probes issue asks.
add_executable(mutation_tests mutation/mutation_test.cpp)
target_link_libraries(mutation_tests PRIVATE phongcheck_glslang phongcheck_render GTest::gtest)
target_compile_definitions(mutation_tests PRIVATE PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
phongcheck_compile_options(mutation_tests)
add_test(NAME mutation COMMAND mutation_tests)
# ~1 min here; under ASan + UBSan (.ci/sanitize, whose default limit is
# 600 s) 551 s at 41 mutants beside the diagnosis test, past 600 at 42.
set_tests_properties(mutation PROPERTIES TIMEOUT 1800)

# Renderers drawn with for real (GL, unlike harness_tests).
add_executable(render_tests render/two_renderers_test.cpp)
target_link_libraries(render_tests PRIVATE phongcheck_glslang phongcheck_render GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
phongcheck_compile_options(render_tests)
gtest_discover_tests(render_tests TEST_PREFIX "render.")

# The diagnosis measured on the cases of tests/diagnose/cases: `diagnosis_cases`
# prints "diagnosed right: D of K; false claims: F in N cases".
add_executable(diagnosis_cases diagnose/diagnosis_cases.cpp)
target_link_libraries(diagnosis_cases PRIVATE phongcheck_glslang phongcheck_render tomlplusplus::tomlplusplus)
target_compile_definitions(diagnosis_cases PRIVATE
  PHONGCHECK_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
phongcheck_compile_options(diagnosis_cases)
# Fails when D < 0.9·K or F > 0 (tests/diagnose/diagnosis_cases.cpp).
add_test(NAME diagnosis COMMAND diagnosis_cases)
# Its time grows with the cases: ~5 min here, ~21 min under ASan + UBSan at
# 78 mistakes (.ci/sanitize); the limit leaves room for the cases to come.
set_tests_properties(diagnosis PROPERTIES TIMEOUT 2700)

# init measured on the projects of tests/init/projects: `init_projects`
# prints "programs found: X/Y; steps mapped right: A/B; steps offered: C/D;
# manifest lines to edit: E" and fails below the floor it states.
add_executable(init_projects init/init_projects.cpp)
target_link_libraries(init_projects PRIVATE phongcheck_glslang phongcheck_render tomlplusplus::tomlplusplus)
target_compile_definitions(init_projects PRIVATE
  PHONGCHECK_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
phongcheck_compile_options(init_projects)
add_test(NAME init-projects COMMAND init_projects)
set_tests_properties(init-projects PROPERTIES TIMEOUT 600)

# The HTML report opened in Debian's Chromium through playwright-core
# (tests/browser/run.sh): no console error or request, every image decoded,
# nothing from a shader runs. Screenshots land in build/browser-artifacts.
add_test(NAME browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:phongcheck>
         ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_BINARY_DIR}/browser-artifacts)
set_tests_properties(browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The browser-agreement test: every pair of tests/browser_agreement/cases
# validated by phongcheck and compared with Chromium's recorded answers
# (tests/browser_agreement/record.mjs refreshes them; browser-recording below
# checks they are current where Chromium is installed). Prints
# "agree: A/N; phongcheck accepts what the browser rejects: X; rejects what it accepts: Y".
add_executable(browser_agreement browser_agreement/agreement_test.cpp)
target_link_libraries(browser_agreement PRIVATE phongcheck_glslang nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
phongcheck_compile_options(browser_agreement)
add_test(NAME browser-agreement COMMAND browser_agreement ${CMAKE_CURRENT_SOURCE_DIR}/browser_agreement/cases
         ${CMAKE_CURRENT_SOURCE_DIR}/browser_agreement/chromium_answers.json
         ${CMAKE_CURRENT_SOURCE_DIR}/browser_agreement/known_differences.toml)
add_test(NAME browser-recording COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_agreement/check_recording.sh
         ${PROJECT_BINARY_DIR}/browser-recording)
set_tests_properties(browser-recording PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
