// The reference images a worker has computed, for the next step that asks
// for the same one. An image depends on the scene as delivered (the values
// a submission's uniforms received: an int shininess differs), the sphere's
// tessellation, the model and the edge band, not on the student's code:
// across a class most steps ask for the same few dozen. Looked up by
// comparing each of those whole (their defaulted ==), so a field added to
// any of them is part of the key without anyone remembering to add it.
#pragma once

#include "harness/suite/suite.h"
#include "reference/reference_image.h"

#include <cstddef>
#include <deque>
#include <memory>

namespace phongcheck {

class ReferenceCache {
 public:
  // What renderReference(delivered, mesh, model, spec.edgeBandPixels) gives;
  // `mesh` must be meshFor(spec). Shared, never copied: an image is megabytes
  // (copying each one cost a single `run` more than the cache saved it).
  [[nodiscard]] std::shared_ptr<const reference::ReferenceImage> imageFor(const SceneSpec& spec, const reference::Scene& delivered,
                                                                         const reference::Mesh& mesh, const reference::ShadingModel& model);
  // The image kept for these, or null; and keeping one computed elsewhere
  // (the reference prefetch's thread), under the same key.
  [[nodiscard]] std::shared_ptr<const reference::ReferenceImage> find(const SceneSpec& spec, const reference::Scene& delivered,
                                                                     const reference::ShadingModel& model) const;
  void remember(const SceneSpec& spec, const reference::Scene& delivered, const reference::ShadingModel& model,
                std::shared_ptr<const reference::ReferenceImage> image);

 private:
  struct Entry {
    int slices, stacks, zeroNormalEvery;
    double edgeBandPixels;
    reference::Scene scene;
    reference::ShadingModel model;
    std::shared_ptr<const reference::ReferenceImage> image;
    std::size_t bytes;
  };
  // A worker's memory limit is 4 GiB by default; the images stay well inside it.
  static constexpr std::size_t kMostBytes = std::size_t(256) << 20;
  std::deque<Entry> entries_;  // oldest first
  std::size_t bytes_ = 0;
};

}  // namespace phongcheck
