// GL work runs in worker processes the parent can kill, so a student's
// endless loop or a driver crash becomes that step's `timeout` or `crash`
// and the run goes on.
//
// Lifecycle:
//   1. The parent builds the whole job list, never touching GL (llvmpipe
//      starts threads, and a process forked after that inherits a broken
//      context).
//   2. runJobs() forks up to `workers` long-lived workers. Each inherits the
//      job list, so a job is sent as its index; the worker runs it (making
//      its GL context on first use) and sends back the StepResult as JSON.
//   3. A job past its deadline gets its worker SIGKILLed (`timeout`); a
//      worker that dies (signal, abort, out of memory under the limit) makes
//      its job `crash`. Either way a fresh worker is forked for later jobs.
//   4. Results come back in job order, whatever order they finished in.
// Workers die with the parent (PR_SET_PDEATHSIG), so killing a run leaves no
// process spinning in a shader.
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace phongcheck {

struct PoolOptions {
  int workers = 2;
  double timeoutSeconds = 5.0;      // per job
  std::size_t memoryLimitMiB = 4096;  // address space of each worker; 0: none
};

struct JobResult {
  StepResult step;
  std::string renderer;  // the worker's renderer, when it made one
  nlohmann::json extra;  // what a job other than a check sends back (a probe's values)
};

// Runs in a worker: the job at `index`. Must not throw for a shader's fault.
using WorkerJob = std::function<JobResult(std::size_t index)>;

// Called in the parent as each job's result arrives (in whatever order they finish).
using JobDone = std::function<void(std::size_t index, const JobResult& result)>;

// `fallbackId(i)` names job i when its worker never answered.
[[nodiscard]] std::vector<JobResult> runJobs(std::size_t jobCount, const WorkerJob& job,
                                             const std::function<std::string(std::size_t)>& fallbackId,
                                             const PoolOptions& options, const JobDone& onDone = {});

// PHONGCHECK_FAULT_INJECT=crash:ID|abort:ID|oom:ID|hang:ID makes a worker fail
// that way when it starts step ID. Tests use it to prove the parent's
// handling of each failure; it does nothing unless set.
void injectFaultFor(const std::string& stepId);
// Whether PHONGCHECK_FAULT_INJECT asks for `kind` at this step ("kind:STEP"),
// for faults injected elsewhere than a worker's start (upload:STEP).
[[nodiscard]] bool faultRequested(const std::string& kind, const std::string& stepId);

}  // namespace phongcheck
