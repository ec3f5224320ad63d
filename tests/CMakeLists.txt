find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(reference_tests
  reference/mesh_test.cpp
  reference/raster_test.cpp
  reference/transforms_test.cpp)
target_link_libraries(reference_tests PRIVATE phongcheck_reference GTest::gtest_main)
phongcheck_compile_options(reference_tests)
gtest_discover_tests(reference_tests TEST_PREFIX "reference.")
