configure_file(core/version.h.in ${PROJECT_BINARY_DIR}/generated/harness/core/version.h @ONLY)

# Everything but the GL and glslang seams: pure logic, testable without a context.
add_library(phongcheck_core STATIC
  bind/binding_plan.cpp
  bind/conventions.cpp
  bind/delivery.cpp
  bind/quantity.cpp
  compare/compare.cpp
  core/diagnostic.cpp
  core/glsl_type.cpp
  core/status.cpp
  pipeline/check_step.cpp
  pipeline/step_result.cpp
  report/atomic_file.cpp
  report/json_report.cpp
  report/terminal_report.cpp
  source/read_source.cpp
  source/shader_source.cpp
  suite/suite.cpp
  suite/toml_reader.cpp
  validate/info_log.cpp
  validate/program_interface.cpp)
target_include_directories(phongcheck_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(phongcheck_core PRIVATE PHONGCHECK_SOURCE_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(phongcheck_core PUBLIC phongcheck_reference tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)
phongcheck_compile_options(phongcheck_core)

# The glslang seam.
add_library(phongcheck_glslang STATIC
  validate/glslang_stage_io.cpp
  validate/glslang_validator.cpp)
target_link_libraries(phongcheck_glslang PUBLIC phongcheck_core PRIVATE glslang::glslang glslang::glslang-default-resource-limits)
phongcheck_compile_options(phongcheck_glslang)

# The GL seam.
add_library(phongcheck_render STATIC
  render/osmesa_renderer.cpp
  render/renderer_factory.cpp)
target_link_libraries(phongcheck_render PUBLIC phongcheck_core PRIVATE PkgConfig::OSMESA)
phongcheck_compile_options(phongcheck_render)

add_executable(phongcheck
  cli/main.cpp
  cli/commands.cpp
  cli/arguments.cpp)
target_link_libraries(phongcheck PRIVATE phongcheck_glslang phongcheck_render CLI11::CLI11)
phongcheck_compile_options(phongcheck)
