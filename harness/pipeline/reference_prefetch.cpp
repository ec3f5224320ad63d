#include "harness/pipeline/reference_prefetch.h"

#include "harness/pipeline/reference_cache.h"

namespace phongcheck {

ReferencePrefetch::ReferencePrefetch(std::vector<WantedReference> wanted, const ReferenceCache* cache, bool ahead)
    : wanted_(std::move(wanted)), images_(wanted_.size()) {
  bool missing = false;
  for (std::size_t i = 0; i < wanted_.size(); ++i) {
    if (cache) images_[i] = cache->find(*wanted_[i].spec, wanted_[i].delivered, wanted_[i].model);
    missing = missing || !images_[i];
  }
  if (missing && ahead) thread_ = std::thread([this] { computeAll(); });
}

ReferencePrefetch::~ReferencePrefetch() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  if (thread_.joinable()) thread_.join();
}

void ReferencePrefetch::computeAll() {
  for (std::size_t i = 0; i < wanted_.size(); ++i) {
    {
      const std::lock_guard lock(mutex_);
      if (stopping_) return;
      if (images_[i]) continue;
    }
    std::shared_ptr<const reference::ReferenceImage> image;
    try {
      image = compute(i);
    } catch (...) {  // out of memory, most likely: thrown again where the image is taken, as if computed there
      const std::lock_guard lock(mutex_);
      failed_ = std::current_exception();
      ready_.notify_all();
      return;
    }
    {
      const std::lock_guard lock(mutex_);
      images_[i] = std::move(image);
      ready_.notify_all();
    }
  }
}

std::shared_ptr<const reference::ReferenceImage> ReferencePrefetch::compute(std::size_t index) const {
  const WantedReference& w = wanted_[index];  // read only, on both threads
  return std::make_shared<const reference::ReferenceImage>(
      reference::renderReference(w.delivered, meshFor(*w.spec), w.model, w.spec->edgeBandPixels));
}

std::shared_ptr<const reference::ReferenceImage> ReferencePrefetch::take(std::size_t index) {
  if (index >= wanted_.size()) return nullptr;
  if (!thread_.joinable()) {  // no thread: computed here, once
    if (!images_[index]) images_[index] = compute(index);
    return images_[index];
  }
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [&] { return images_[index] != nullptr || failed_; });
  if (!images_[index]) std::rethrow_exception(failed_);
  return images_[index];
}

}  // namespace phongcheck
