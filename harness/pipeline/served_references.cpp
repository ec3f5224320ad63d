#include "harness/pipeline/served_references.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace phongcheck {
namespace {

std::unique_ptr<const ReferenceCache>& served() {
  static std::unique_ptr<const ReferenceCache> cache;
  return cache;
}

}  // namespace

void computeServedReferences(const Suite& suite, unsigned threads) {
  struct Wanted {
    const SceneSpec* spec;
    const reference::ShadingModel* model;
    std::shared_ptr<const reference::ReferenceImage> image;
  };
  std::vector<Wanted> wanted;
  for (const StepSpec& step : suite.steps)
    for (const SceneSpec& scene : step.scenes) wanted.push_back({&scene, &step.model, nullptr});

  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < wanted.size();) {
      try {
        wanted[i].image = std::make_shared<const reference::ReferenceImage>(reference::renderReference(
            wanted[i].spec->scene, meshFor(*wanted[i].spec), *wanted[i].model, wanted[i].spec->edgeBandPixels));
      } catch (...) {  // out of memory: the command that wants this one computes it
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::max(threads, 1u); ++t) pool.emplace_back(work);
    work();
  }
  auto cache = std::make_unique<ReferenceCache>();
  // A scene's delivered values are its own unless the program's inputs change them (delivery.h).
  for (const Wanted& w : wanted) cache->remember(*w.spec, w.spec->scene, *w.model, w.image);
  served() = std::move(cache);
}

const ReferenceCache* servedReferences() { return served().get(); }

}  // namespace phongcheck
