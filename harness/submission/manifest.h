// A submission's phongcheck.toml (DESIGN.md "The submission manifest"):
// which shader files serve which step, the student's names for semantic
// quantities ([bind]), constant uniforms ([set], and `set` per step) and
// macros the page defines ([defines], and `defines` per step).
// A manifest that cannot be used at all is an error list (exit 2); a
// problem inside one step's sources is left for that step (invalid).
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"
#include "harness/suite/suite.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phongcheck {

struct SourceRef {
  std::filesystem::path file;  // absolute, inside the manifest's folder
  std::string shown;           // as written in the manifest, for messages
  std::string shownFile;       // its file part, as diagnostics name it
  std::string selector;        // "VSHADER_SOURCE" in "ProjC.js:VSHADER_SOURCE"; empty for a plain file
};

struct ManifestStep {
  std::string id;
  SourceRef vertex;
  SourceRef fragment;
  std::map<std::string, std::vector<double>> constants;  // this step's `set`, over [set]
  std::vector<Define> defines;                           // [defines], with this step's `defines` over them
};

struct Manifest {
  std::filesystem::path file;
  std::filesystem::path directory;  // where its sources are
  std::vector<ManifestStep> steps;
  std::map<std::string, std::string> bindings;
  std::map<std::string, std::vector<double>> constants;
  std::vector<Define> defines;  // macros the page's JavaScript puts in (`[defines]`), for every step
  WebglTarget webgl;             // what the page compiles for (`[webgl]`): version, extensions, device limits
  // Each name [bind] or a [set] (a step's own too) gives a value, with the
  // line of its first mention: for the run's check that some program has it.
  std::map<std::string, int> inputNameLines;
  [[nodiscard]] const ManifestStep* find(const std::string& id) const;
};

struct ManifestOrError {
  Manifest manifest;
  std::vector<Diagnostic> errors;
};

inline constexpr const char* kManifestName = "phongcheck.toml";

// `path` is the manifest itself or the folder holding phongcheck.toml. Its
// sources are in its own folder, or in `sourcesIn` when given (a manifest
// `init` wrote for `grade`, kept apart from the student's files).
[[nodiscard]] ManifestOrError loadManifest(const std::filesystem::path& path, const Suite& suite,
                                           const std::filesystem::path& sourcesIn = {});

}  // namespace phongcheck
