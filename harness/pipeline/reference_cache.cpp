#include "harness/pipeline/reference_cache.h"

#include <algorithm>

namespace phongcheck {

std::shared_ptr<const reference::ReferenceImage> ReferenceCache::find(const SceneSpec& spec, const reference::Scene& delivered,
                                                                      const reference::ShadingModel& model) const {
  const auto same = [&](const Entry& e) {
    return e.slices == spec.slices && e.stacks == spec.stacks && e.zeroNormalEvery == spec.zeroNormalEvery &&
           e.edgeBandPixels == spec.edgeBandPixels && e.scene == delivered && e.model == model;
  };
  const auto it = std::find_if(entries_.begin(), entries_.end(), same);
  return it == entries_.end() ? nullptr : it->image;
}

void ReferenceCache::remember(const SceneSpec& spec, const reference::Scene& delivered, const reference::ShadingModel& model,
                              std::shared_ptr<const reference::ReferenceImage> image) {
  if (!image || !image->ok() || find(spec, delivered, model)) return;
  const std::size_t bytes = image->raster.fragments.size() * sizeof(reference::Fragment) +
                            image->raster.coverage.size() * sizeof(reference::Coverage) +
                            (image->colour.size() + image->spread.size()) * sizeof(glm::dvec3) + image->undefined.size() * sizeof(reference::Undefined);
  if (bytes > kMostBytes) return;
  while (!entries_.empty() && bytes_ + bytes > kMostBytes) {
    bytes_ -= entries_.front().bytes;
    entries_.pop_front();
  }
  entries_.push_back({spec.slices, spec.stacks, spec.zeroNormalEvery, spec.edgeBandPixels, delivered, model, std::move(image), bytes});
  bytes_ += bytes;
}

std::shared_ptr<const reference::ReferenceImage> ReferenceCache::imageFor(const SceneSpec& spec, const reference::Scene& delivered,
                                                                          const reference::Mesh& mesh, const reference::ShadingModel& model) {
  if (auto kept = find(spec, delivered, model)) return kept;
  auto image = std::make_shared<const reference::ReferenceImage>(reference::renderReference(delivered, mesh, model, spec.edgeBandPixels));
  remember(spec, delivered, model, image);
  return image;
}

}  // namespace phongcheck
