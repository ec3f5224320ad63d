// Reading one scene's settings from TOML: what the ladder's [defaults], its
// [[step.scene]] tables and the stress catalogue's scenes share. A scene
// starts from the defaults and overrides what it names.
#pragma once

#include "harness/suite/suite.h"
#include "harness/suite/toml_reader.h"

#include <array>
#include <string_view>

namespace phongcheck {

inline constexpr std::array<std::string_view, 11> kSceneKeys{
    "image", "background", "sphere", "camera", "model", "lights", "material",
    "tolerance", "strict_tolerance", "edge_band_px", "allowed_failing_pixels"};

// `materials` is the file's [materials] table (may be null), for `material = "name"`.
void readSceneSettings(toml_reader::Reader& r, const toml::table& t, const toml::table* materials, SceneSpec& spec);

}  // namespace phongcheck
