find_package(benchmark REQUIRED)
add_executable(phongcheck_bench stages_bench.cpp init_bench.cpp cli_bench.cpp grade_bench.cpp)
target_link_libraries(phongcheck_bench PRIVATE phongcheck_glslang phongcheck_render benchmark::benchmark)
target_compile_definitions(phongcheck_bench PRIVATE
  PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders"
  PHONGCHECK_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests"
  PHONGCHECK_BINARY="$<TARGET_FILE:phongcheck>")
add_dependencies(phongcheck_bench phongcheck)
phongcheck_compile_options(phongcheck_bench)
