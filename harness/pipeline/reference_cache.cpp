#include "harness/pipeline/reference_cache.h"

#include <algorithm>

namespace phongcheck {

std::shared_ptr<const reference::ReferenceImage> ReferenceCache::imageFor(const SceneSpec& spec, const reference::Scene& delivered,
                                                                          const reference::Mesh& mesh, const reference::ShadingModel& model) {
  const auto same = [&](const Entry& e) {
    return e.slices == spec.slices && e.stacks == spec.stacks && e.zeroNormalEvery == spec.zeroNormalEvery &&
           e.edgeBandPixels == spec.edgeBandPixels && e.scene == delivered && e.model == model;
  };
  if (const auto it = std::find_if(entries_.begin(), entries_.end(), same); it != entries_.end()) return it->image;
  auto image = std::make_shared<const reference::ReferenceImage>(reference::renderReference(delivered, mesh, model, spec.edgeBandPixels));
  if (!image->ok()) return image;
  const std::size_t bytes = image->raster.fragments.size() * sizeof(reference::Fragment) +
                            image->raster.coverage.size() * sizeof(reference::Coverage) +
                            (image->colour.size() + image->spread.size()) * sizeof(glm::dvec3) + image->undefined.size() * sizeof(reference::Undefined);
  if (bytes > kMostBytes) return image;
  while (!entries_.empty() && bytes_ + bytes > kMostBytes) {
    bytes_ -= entries_.front().bytes;
    entries_.pop_front();
  }
  entries_.push_back({spec.slices, spec.stacks, spec.zeroNormalEvery, spec.edgeBandPixels, delivered, model, image, bytes});
  bytes_ += bytes;
  return image;
}

}  // namespace phongcheck
