// With --html, each failing scene's images (written by a worker as PNG files
// through the image plug-in) are read back into its result, for the page to
// embed. A folder that was only the run's own temporary one is emptied and
// its files forgotten, so no report names a file that is gone.
#pragma once

#include "harness/pipeline/step_result.h"

namespace phongcheck {

// Where one could not be read, a warning on its step says so.
void takeScenePictures(RunResult& run, bool filesAreTemporary);

// A PNG file's width and height from its header; {0, 0} when it is not one.
[[nodiscard]] std::pair<int, int> pngSize(const std::string& bytes);

}  // namespace phongcheck
