# Every outside library, found in one place. All come from Debian's packages
# (see the README's install line and .ci/run).
find_package(Threads REQUIRED)          # glslang's config needs it first
find_package(glslang 12 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# OpenImageIO is only linked into the image plug-in, which is loaded at run
# time when an image is written (it costs ~0.5 s of start-up otherwise).
find_package(OpenImageIO CONFIG REQUIRED)
if(TARGET OpenImageIO::OpenImageIO)
  # Its config lists /usr/include/opencv4, absent without libopencv-dev.
  foreach(tgt OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    if(TARGET ${tgt})
      get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
      if(dirs)
        list(FILTER dirs EXCLUDE REGEX "opencv4")
        set_target_properties(${tgt} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
      endif()
    endif()
  endforeach()
endif()
