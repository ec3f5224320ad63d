// The lecture model's reference image of each scene a step will judge,
// computed on a thread of its own while the renderer compiles and draws.
// A reference needs nothing from the draw, and it is CPU work (~11 ms a
// scene here, a sixth of checking one step); done after each draw, as it
// was, it waited for the renderer and the renderer for it.
//
// take(i) gives scene i's image, waiting for it if the thread is not there
// yet. Destroying the prefetch stops the thread after the image in hand
// (a step that turns out invalid wastes one at most) and joins it. Where
// no core is free (as many workers as cores), a second thread only slows
// the other worker: then there is none, and take(i) computes in place.
#pragma once

#include "harness/suite/suite.h"
#include "reference/reference_image.h"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace phongcheck {

class ReferenceCache;

struct WantedReference {
  const SceneSpec* spec = nullptr;
  reference::Scene delivered;  // the scene as the program receives it
  reference::ShadingModel model;
};

class ReferencePrefetch {
 public:
  // What `cache` holds already is taken from it here, not computed again;
  // with `ahead`, a thread computes the rest, in order.
  ReferencePrefetch(std::vector<WantedReference> wanted, const ReferenceCache* cache, bool ahead);
  ~ReferencePrefetch();
  ReferencePrefetch(const ReferencePrefetch&) = delete;
  ReferencePrefetch& operator=(const ReferencePrefetch&) = delete;

  // Scene i's image: renderReference(delivered, meshFor(*spec), model,
  // spec->edgeBandPixels), the same as computing it here.
  [[nodiscard]] std::shared_ptr<const reference::ReferenceImage> take(std::size_t index);

 private:
  void computeAll();
  [[nodiscard]] std::shared_ptr<const reference::ReferenceImage> compute(std::size_t index) const;

  std::vector<WantedReference> wanted_;
  std::vector<std::shared_ptr<const reference::ReferenceImage>> images_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::exception_ptr failed_;  // what computing an image threw
  bool stopping_ = false;
  std::thread thread_;  // last: started once everything above is
};

}  // namespace phongcheck
