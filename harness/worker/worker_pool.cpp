#include "harness/worker/worker_pool.h"

#include "harness/core/descriptor_io.h"
#include "harness/core/resident_memory.h"
#include "harness/core/sanitizers.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string_view>
#include <vector>

namespace phongcheck {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kOutOfMemoryExit = 86;

[[noreturn]] void workerLoop(int jobsIn, int resultsOut, const WorkerJob& job, std::size_t memoryLimitMiB) {
  if (memoryLimitMiB > 0 && !kAddressSanitizer) {  // ASan's shadow memory needs the address space
    const rlim_t bytes = rlim_t(memoryLimitMiB) << 20;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
  pretouchHeap();  // after the limit: under a small one it is skipped, not fatal
  const auto send = [resultsOut](const JobMessage& m) {
    const std::string message = encodeJobMessage(m);
    const auto size = std::uint32_t(message.size());
    if (!writeAll(resultsOut, &size, sizeof size) || !writeAll(resultsOut, message.data(), message.size())) _exit(0);
  };
  const SendProvisional provisional = [&send](const JobResult& r) { send({true, r}); };
  std::uint32_t index = 0;
  while (readAll(jobsIn, &index, sizeof index)) {
    JobMessage message;
    try {
      message.result = job(index, provisional);
    } catch (const std::bad_alloc&) {
      _exit(kOutOfMemoryExit);
    } catch (const std::exception& e) {
      message.result = JobResult{};
      message.result.step.status = Status::Error;
      message.result.step.reason = std::string("internal error in the worker: ") + e.what();
    }
    send(message);
  }
  _exit(0);  // the parent closed the job pipe: no more work
}

struct Worker {
  pid_t pid = -1;
  int jobsOut = -1;    // parent writes job indices
  int resultsIn = -1;  // parent reads results
  std::optional<std::size_t> job;
  Clock::time_point deadline;
  std::optional<JobResult> provisional;  // the job's verdict, while its diagnosis runs
  std::string buffer;
};

std::optional<Worker> spawnWorker(const WorkerJob& job, std::size_t memoryLimitMiB, const std::vector<Worker>& others) {
  int jobs[2], results[2];
  if (pipe(jobs) != 0) return std::nullopt;
  if (pipe(results) != 0) {
    close(jobs[0]), close(jobs[1]);
    return std::nullopt;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {jobs[0], jobs[1], results[0], results[1]}) close(fd);
    return std::nullopt;
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(0);  // the parent died before prctl took hold
    // Hold no other worker's pipe ends, or that worker never sees EOF.
    for (const auto& other : others) {
      if (other.pid < 0) continue;
      close(other.jobsOut);
      close(other.resultsIn);
    }
    close(jobs[1]);
    close(results[0]);
    workerLoop(jobs[0], results[1], job, memoryLimitMiB);
  }
  close(jobs[0]);
  close(results[1]);
  Worker w;
  w.pid = pid;
  w.jobsOut = jobs[1];
  w.resultsIn = results[0];
  return w;
}

void retire(Worker& w) {
  close(w.jobsOut);
  close(w.resultsIn);
  w.pid = -1;
}

std::string deathReason(int status, std::size_t memoryLimitMiB) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "the worker died of signal " + std::to_string(sig) + " (" + strsignal(sig) +
           ") while checking this step; a driver or shader crash";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kOutOfMemoryExit) {
    return "the worker ran out of memory (limit " + std::to_string(memoryLimitMiB) + " MiB) while checking this step";
  }
  return "the worker exited (status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
         ") without answering";
}

JobResult failedJob(std::string id, Status status, std::string reason) {
  JobResult r;
  r.step.id = std::move(id);
  r.step.status = status;
  r.step.reason = std::move(reason);
  return r;
}

}  // namespace

void injectFaultFor(const FaultInjection& fault, const std::string& stepId) {
  if (fault.at("crash", stepId)) raise(SIGSEGV);
  if (fault.at("abort", stepId)) std::abort();
  if (fault.at("hang", stepId)) for (;;) pause();
  if (fault.at("oom", stepId)) {
    // Address space runs out without touching the pages (touching 1 GiB
    // takes seconds here: page faults are slow on this kind of VM).
    std::vector<std::unique_ptr<char[]>> hog;
    for (;;) hog.emplace_back(new char[std::size_t(64) << 20]);
  }
}

struct WorkerPool::Impl {
  WorkerJob job;
  std::function<std::string(std::size_t)> fallbackId;
  PoolOptions options;
  std::vector<Worker> workers;  // alive between runs: each keeps its GL context and caches
};

WorkerPool::WorkerPool(WorkerJob job, std::function<std::string(std::size_t)> fallbackId, PoolOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->job = std::move(job);
  impl_->fallbackId = std::move(fallbackId);
  impl_->options = options;
  signal(SIGPIPE, SIG_IGN);  // a worker that died must not take the parent with it
}

WorkerPool::~WorkerPool() {
  // Each worker is waited for: a command that has ended leaves none behind
  // (one still exiting held an unmounted folder busy).
  for (auto& w : impl_->workers) {
    if (w.pid < 0) continue;
    close(w.jobsOut);  // EOF: the worker exits by itself
    int wstatus = 0;
    waitpid(w.pid, &wstatus, 0);
    close(w.resultsIn);
  }
}

std::vector<JobResult> WorkerPool::run(const std::vector<std::size_t>& jobs, const JobDone& onDone) {
  const std::size_t jobCount = jobs.size();
  const auto& options = impl_->options;
  const auto& fallbackId = impl_->fallbackId;
  auto& workers = impl_->workers;
  std::vector<std::optional<JobResult>> results(jobCount);
  std::size_t next = 0, done = 0;
  const int poolSize = std::max(1, std::min<int>(options.workers, int(jobCount)));
  const auto timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeoutSeconds));
  const auto diagnosisTimeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.diagnosisSeconds));

  // A worker's `job` is the position in `jobs` it is running.
  auto finish = [&](Worker& w, JobResult r) {
    if (r.step.id.empty()) r.step.id = fallbackId(jobs[*w.job]);  // a worker that failed before it knew the step
    if (onDone) onDone(jobs[*w.job], r);
    results[*w.job] = std::move(r);
    w.job.reset();
    w.provisional.reset();
    ++done;
  };
  // The worker is stopped; its job ends as `status` with `reason` (empty:
  // how it died), or, once its verdict came, with that verdict kept.
  auto bury = [&](Worker& w, Status status, const std::string& reason) {
    kill(w.pid, SIGKILL);
    int wstatus = 0;
    waitpid(w.pid, &wstatus, 0);
    const std::string why = reason.empty() ? deathReason(wstatus, options.memoryLimitMiB) : reason;
    if (w.job && w.provisional) {
      JobResult kept = std::move(*w.provisional);
      kept.step.warnings.push_back("diagnosis cut short: " + why + "; the verdict stands, but what it found is missing");
      finish(w, std::move(kept));
    } else if (w.job) {
      finish(w, failedJob(fallbackId(jobs[*w.job]), status, why));
    }
    retire(w);
  };

  while (done < jobCount) {
    if (options.interrupted && *options.interrupted) {
      for (auto& w : workers)
        if (w.pid >= 0 && w.job) bury(w, Status::Error, "interrupted");
      break;
    }
    // Start workers as needed and hand out jobs.
    std::erase_if(workers, [](const Worker& w) { return w.pid < 0; });
    while (int(workers.size()) < poolSize && next < jobCount) {
      auto w = spawnWorker(impl_->job, options.memoryLimitMiB, workers);
      if (!w) {
        results[next] = failedJob(fallbackId(jobs[next]), Status::Error, std::string("cannot start a worker: ") + std::strerror(errno));
        if (onDone) onDone(jobs[next], *results[next]);
        ++next, ++done;
        continue;
      }
      workers.push_back(std::move(*w));
    }
    for (auto& w : workers) {
      if (w.job || next >= jobCount) continue;
      const auto index = std::uint32_t(jobs[next]);
      w.job = next++;
      w.deadline = Clock::now() + timeout;
      if (!writeAll(w.jobsOut, &index, sizeof index)) bury(w, Status::Crash, "");
    }

    std::vector<pollfd> fds;
    auto soonest = Clock::time_point::max();
    for (const auto& w : workers) {
      if (w.pid < 0 || !w.job) continue;
      fds.push_back({w.resultsIn, POLLIN, 0});
      soonest = std::min(soonest, w.deadline);
    }
    if (fds.empty()) continue;
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(soonest - Clock::now()).count();
    const int ready = poll(fds.data(), fds.size(), int(std::clamp<long long>(wait + 1, 0, 60000)));
    if (ready < 0 && errno != EINTR) break;

    for (auto& w : workers) {
      if (w.pid < 0 || !w.job) continue;
      const auto fd = std::find_if(fds.begin(), fds.end(), [&](const pollfd& p) { return p.fd == w.resultsIn; });
      if (fd != fds.end() && (fd->revents & (POLLIN | POLLHUP | POLLERR))) {
        char chunk[65536];
        const ssize_t n = ::read(w.resultsIn, chunk, sizeof chunk);
        if (n <= 0) {
          bury(w, Status::Crash, "");
          continue;
        }
        w.buffer.append(chunk, std::size_t(n));
        // Every whole message read: a verdict and the final result can come in one read.
        std::uint32_t size = 0;
        while (w.job && w.buffer.size() >= sizeof size) {
          std::memcpy(&size, w.buffer.data(), sizeof size);
          if (w.buffer.size() < sizeof size + size) break;
          auto message = decodeJobMessage(std::string_view(w.buffer).substr(sizeof size, size));
          w.buffer.erase(0, sizeof size + size);
          if (!message) {
            bury(w, Status::Error, "the worker sent a malformed result");
          } else if (message->provisional) {
            w.provisional = std::move(message->result);
            w.deadline = Clock::now() + diagnosisTimeout;
          } else {
            finish(w, std::move(message->result));
          }
        }
        if (w.pid < 0 || !w.job) continue;
      }
      if (w.job && Clock::now() >= w.deadline) {
        bury(w, Status::Timeout,
             w.provisional ? "it ran past its own limit of " + fmt::format("{:g}", options.diagnosisSeconds) + " s (--diagnosis-timeout)"
                           : "did not finish within " + fmt::format("{:g}", options.timeoutSeconds) +
                                 " s (an endless or very long loop in a shader?); its worker was stopped");
      }
    }
  }
  std::vector<JobResult> out;
  out.reserve(jobCount);
  for (std::size_t i = 0; i < jobCount; ++i)
    out.push_back(results[i] ? std::move(*results[i]) : failedJob(fallbackId(jobs[i]), Status::Error, "not run (interrupted)"));
  return out;
}

std::vector<JobResult> runJobs(std::size_t jobCount, const WorkerJob& job,
                               const std::function<std::string(std::size_t)>& fallbackId, const PoolOptions& options,
                               const JobDone& onDone) {
  WorkerPool pool(job, fallbackId, options);
  std::vector<std::size_t> all(jobCount);
  for (std::size_t i = 0; i < jobCount; ++i) all[i] = i;
  return pool.run(all, onDone);
}

}  // namespace phongcheck
