# libFuzzer targets, built by clang alone: configure a separate build with
#   CXX=clang++-14 cmake -S . -B build-fuzz -DPHONGCHECK_FUZZ=ON
# and `cmake --build build-fuzz --target fuzz`; tests/fuzz/run.sh runs them.
# Every target is built with AddressSanitizer and UndefinedBehaviorSanitizer.
set(PHONGCHECK_FUZZ_TARGETS js_extract html_extract manifest reports glsl_text)
foreach(name ${PHONGCHECK_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE phongcheck_core)
  target_compile_definitions(fuzz_${name} PRIVATE PHONGCHECK_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  phongcheck_compile_options(fuzz_${name})
  list(APPEND fuzz_executables fuzz_${name})
endforeach()
add_custom_target(fuzz DEPENDS ${fuzz_executables})
