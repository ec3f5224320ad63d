# The CPU reference: a pure library (GLM only — no GL, files or images).
add_library(phongcheck_reference STATIC
  analytic_sphere.cpp
  catalogue.cpp
  conditioning.cpp
  intermediates.cpp
  lighting.cpp
  mesh.cpp
  models.cpp
  raster.cpp
  reference_image.cpp
  transforms.cpp)
target_include_directories(phongcheck_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phongcheck_reference PUBLIC glm::glm)
phongcheck_compile_options(phongcheck_reference)
