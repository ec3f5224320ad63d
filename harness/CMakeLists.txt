configure_file(core/version.h.in ${PROJECT_BINARY_DIR}/generated/harness/core/version.h @ONLY)

# Everything but the GL and glslang seams: pure logic, testable without a context.
add_library(phongcheck_core STATIC
  bind/binding_plan.cpp
  bind/conventions.cpp
  bind/delivery.cpp
  bind/quantity.cpp
  compare/compare.cpp
  diagnose/finding.cpp
  diagnose/term_fit.cpp
  diagnose/undefined_ops.cpp
  images/artifacts.cpp
  core/clean_text.cpp
  core/descriptor_io.cpp
  core/diagnostic.cpp
  core/glsl_type.cpp
  core/plugin_path.cpp
  core/resident_memory.cpp
  core/natural_order.cpp
  core/sha256.cpp
  core/terminal.cpp
  core/text_diff.cpp
  core/status.cpp
  pipeline/arrival.cpp
  pipeline/check_step.cpp
  pipeline/precision_check.cpp
  pipeline/reference_cache.cpp
  pipeline/reference_prefetch.cpp
  pipeline/served_references.cpp
  study/study.cpp
  pipeline/step_result.cpp
  pipeline/step_result_json.cpp
  probe/instrument.cpp
  probe/divergence.cpp
  probe/first_use.cpp
  probe/upload_check.cpp
  probe/nan_source.cpp
  probe/probe_draw.cpp
  probe/probe_run.cpp
  grade/class_grade.cpp
  grade/course_points.cpp
  grade/result_cache.cpp
  report/ci_annotations.cpp
  report/class_report.cpp
  report/gradescope_report.cpp
  report/html_report.cpp
  report/output_file.cpp
  report/scene_pictures.cpp
  report/versions_report.cpp
  report/svg_chart.cpp
  report/json_report.cpp
  report/junit_report.cpp
  report/terminal_report.cpp
  source/html_scan.cpp
  source/js_lexer.cpp
  source/js_scan.cpp
  source/js_strings.cpp
  source/read_source.cpp
  source/script_extract.cpp
  source/shader_source.cpp
  init/discover.cpp
  init/init_project.cpp
  init/manifest_text.cpp
  init/program_reading.cpp
  init/step_mapping.cpp
  init/webgl_version.cpp
  submission/manifest.cpp
  submission/unused_names.cpp
  suite/scene_reader.cpp
  suite/stress.cpp
  suite/suite.cpp
  suite/toml_reader.cpp
  validate/character_set.cpp
  validate/glsl_facts.cpp
  validate/glsl_text.cpp
  validate/info_log.cpp
  validate/program_interface.cpp
  validate/remembering_validator.cpp
  validate/webgl_names.cpp
  validate/webgl_text.cpp
  watch/file_watch.cpp
  worker/job_message.cpp
  worker/worker_pool.cpp)
target_include_directories(phongcheck_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(phongcheck_core PRIVATE PHONGCHECK_SOURCE_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
find_package(Threads REQUIRED)  # the reference prefetch's thread
target_link_libraries(phongcheck_core PUBLIC phongcheck_reference tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt pugixml::pugixml Threads::Threads ${CMAKE_DL_LIBS})
phongcheck_compile_options(phongcheck_core)

# The glslang seam.
add_library(phongcheck_glslang STATIC
  validate/glslang_facts.cpp
  validate/glslang_for_loops.cpp
  validate/glslang_loop_check.cpp
  validate/glslang_dead_values.cpp
  validate/glslang_hidden_locals.cpp
  validate/glslang_unset_locals.cpp
  validate/glslang_complexity.cpp
  validate/glslang_global_init.cpp
  validate/glslang_resource_limits.cpp
  validate/glslang_stage_io.cpp
  validate/glslang_validator.cpp)
target_link_libraries(phongcheck_glslang PUBLIC phongcheck_core PRIVATE glslang::glslang glslang::glslang-default-resource-limits)
phongcheck_compile_options(phongcheck_glslang)

# The GL seam, linked in: for tests and benchmarks that draw in process.
add_library(phongcheck_render STATIC
  render/llvmpipe_text.cpp
  render/osmesa_renderer.cpp
  render/renderer_factory.cpp)
target_link_libraries(phongcheck_render PUBLIC phongcheck_core PRIVATE PkgConfig::OSMESA)
phongcheck_compile_options(phongcheck_render)

# The GL seam as a plug-in, for the executable: only the worker that draws
# loads libOSMesa and libLLVM (render/renderer_plugin.h).
add_library(phongcheck_render_plugin MODULE render/llvmpipe_text.cpp render/osmesa_renderer.cpp render/renderer_plugin.cpp
            core/glsl_type.cpp)
set_target_properties(phongcheck_render_plugin PROPERTIES PREFIX "lib" OUTPUT_NAME phongcheck_render)
target_include_directories(phongcheck_render_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(phongcheck_render_plugin PRIVATE PkgConfig::OSMESA)
phongcheck_compile_options(phongcheck_render_plugin)
add_library(phongcheck_render_loader STATIC render/renderer_loader.cpp)
target_link_libraries(phongcheck_render_loader PUBLIC phongcheck_core)
phongcheck_compile_options(phongcheck_render_loader)

add_executable(phongcheck
  cli/main.cpp
  cli/arguments.cpp
  cli/command_support.cpp
  cli/commands.cpp
  cli/step_plan.cpp
  cli/stress_command.cpp
  cli/study_command.cpp
  cli/init_command.cpp
  cli/init_job.cpp
  cli/class_output.cpp
  cli/grade_command.cpp
  cli/merge_command.cpp
  cli/progress_line.cpp
  cli/probe_command.cpp
  cli/program_key.cpp
  cli/versions_command.cpp
  cli/watch_command.cpp
  serve/command_server.cpp
  serve/server_client.cpp
  serve/server_wire.cpp)
target_link_libraries(phongcheck PRIVATE phongcheck_glslang phongcheck_render_loader CLI11::CLI11)
phongcheck_compile_options(phongcheck)

# The image plug-in: the only target that links OpenImageIO, loaded with
# dlopen from beside the executable when an artifact is written.
add_library(phongcheck_images MODULE images/image_plugin.cpp)
set_target_properties(phongcheck_images PROPERTIES PREFIX "lib" OUTPUT_NAME phongcheck_images)
target_include_directories(phongcheck_images PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(phongcheck_images PRIVATE OpenImageIO::OpenImageIO)
phongcheck_compile_options(phongcheck_images)
add_dependencies(phongcheck phongcheck_images phongcheck_render_plugin)
