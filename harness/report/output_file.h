// Where reports and other outputs go. What a path names is looked at, not
// assumed: a regular file (or one not there yet) is written whole or not at
// all (a temporary file beside it, flushed, renamed over it); a symbolic
// link is followed and its target written that way; a device, pipe or
// socket (/dev/stdout, a CI's log pipe) is written directly. Every output
// path of a run is checked before the run starts, so a run never ends with
// its report lost to a path that could not have worked.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace phongcheck {

struct OutputPath {
  std::string option;  // as shown in messages: "--json"
  std::string path;    // as given; empty: not asked for
};

// One message per problem: a folder, a missing or read-only folder, a loop of
// symbolic links, a name too long, two outputs on one file. Empty: all good.
[[nodiscard]] std::vector<std::string> checkOutputPaths(const std::vector<OutputPath>& outputs);

// Whether writing `path` would write the process's standard output (so the
// terminal report should go elsewhere).
[[nodiscard]] bool isStandardOutput(const std::string& path);

// Removes a previous run's report at `path` (a regular file, through links;
// a device or pipe is left alone), so that a run that is killed leaves no
// stale report to be read as its own. Empty on success, else why not.
[[nodiscard]] std::string removeStaleOutput(const std::string& path);

// Empty on success, else what went wrong; a regular target is left untouched then.
[[nodiscard]] std::string writeOutputFile(const std::filesystem::path& path, const std::string& contents);

}  // namespace phongcheck
