// The lecture model's reference image of every scene of the bundled suite,
// computed once by `serve` before it forks a child per command. Each
// command it serves, and each worker that command forks, inherits them
// (copy-on-write pages, never written) and finds its ladder's images made:
// a served `run` spends no time on them. An image is found by the same key
// as in any ReferenceCache (the scene as delivered, the mesh, the model), so
// a submission whose delivery differs (an int shininess), an accepted
// variant or another suite computes its own, as before.
#pragma once

#include "harness/pipeline/reference_cache.h"
#include "harness/suite/suite.h"

namespace phongcheck {

// Once, in the server, before any fork (its threads are joined on return).
// An image that cannot be made is left out: the command that wants it
// computes it and reports why.
void computeServedReferences(const Suite& suite, unsigned threads);

// What computeServedReferences made, or null in a process `serve` did not fork.
[[nodiscard]] const ReferenceCache* servedReferences();

}  // namespace phongcheck
