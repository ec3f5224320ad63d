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
//      A job may first send a provisional result (a step's verdict, before
//      its diagnosis): from then on its deadline is the diagnosis's own, and
//      if that passes, or the worker dies, the provisional result stands,
//      with a warning that the diagnosis was cut short.
//   4. Results come back in job order, whatever order they finished in.
// Workers die with the parent (PR_SET_PDEATHSIG), so killing a run leaves no
// process spinning in a shader.
#pragma once

#include "harness/core/fault_injection.h"
#include "harness/worker/job_message.h"

#include <csignal>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace phongcheck {

struct PoolOptions {
  int workers = 2;
  double timeoutSeconds = 5.0;      // per job, until its provisional result if it sends one
  double diagnosisSeconds = 30.0;   // after a provisional result: what the rest of the job may take
  std::size_t memoryLimitMiB = 4096;  // address space of each worker; 0: none
  // Set by a signal handler (watch's Ctrl-C): the batch stops at once, its
  // busy workers killed, what did not finish `error` ("interrupted").
  const volatile std::sig_atomic_t* interrupted = nullptr;
};

// In a worker: sends the job's provisional result to the parent at once.
using SendProvisional = std::function<void(const JobResult&)>;

// Runs in a worker: the job at `index`. Must not throw for a shader's fault.
using WorkerJob = std::function<JobResult(std::size_t index, const SendProvisional& provisional)>;

// Called in the parent as each job's result arrives (in whatever order they finish).
using JobDone = std::function<void(std::size_t index, const JobResult& result)>;

// Workers that outlive one batch of jobs (`watch`): each keeps its GL
// context, its compiled programs' JIT and its caches from one run() to the
// next. A worker stopped for a timeout or lost to a crash is replaced by a
// fresh one when next needed. The destructor ends them all.
class WorkerPool {
 public:
  // `fallbackId(i)` names job i when its worker never answered.
  WorkerPool(WorkerJob job, std::function<std::string(std::size_t)> fallbackId, PoolOptions options);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  // Runs these jobs (indices into the list the workers were forked with);
  // results in the order of `jobs`; `onDone` gets the job's index.
  [[nodiscard]] std::vector<JobResult> run(const std::vector<std::size_t>& jobs, const JobDone& onDone = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One batch in a pool of its own (check, run, stress).
[[nodiscard]] std::vector<JobResult> runJobs(std::size_t jobCount, const WorkerJob& job,
                                             const std::function<std::string(std::size_t)>& fallbackId,
                                             const PoolOptions& options, const JobDone& onDone = {});

// In a worker starting step `stepId`: the crash, abort, oom or hang `fault` asks for there.
void injectFaultFor(const FaultInjection& fault, const std::string& stepId);

}  // namespace phongcheck
