# One place for the warning and floating-point flags every target gets.
option(PHONGCHECK_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)

function(phongcheck_compile_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  # Every struct here gives its members defaults, so an aggregate that names
  # only the first few is intended: -Wmissing-field-initializers is noise.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
    # The reference must give the same bits in every build: no FMA contraction
    # (measured: -O3 -march=native moved results by 1.6e-14 without this).
    -ffp-contract=off)
  if(PHONGCHECK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
