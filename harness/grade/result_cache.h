// `grade`'s results kept between runs, under OUT/.cache: a step's result is
// stored by the digest of everything that decides it (programKey: sources,
// names, defines, bindings, constants, precision), salted with the build of
// phongcheck and the suite's files, so a change to any of them misses.
// Only results the program decides are kept (pass, fail, invalid,
// skipped): a timeout, crash or error may be the machine's, and is checked
// again next time. Each entry's failing-scene images sit in a folder of its
// own, named by the same digest, which the worker writes them into.
#pragma once

#include "harness/pipeline/step_result.h"
#include "harness/suite/suite.h"

#include <filesystem>
#include <optional>
#include <string>

namespace phongcheck {

struct CachedStep {
  StepResult step;
  std::string renderer;
};

class ResultCache {
 public:
  // `folder` is OUT/.cache; `suite` and the executable's build salt every key.
  ResultCache(std::filesystem::path folder, const Suite& suite);

  // The digest of a program key (cli/program_key.h), with the salt.
  [[nodiscard]] std::string digestOf(const std::string& programKey) const;
  // Where the program with this digest gets its images written.
  [[nodiscard]] std::filesystem::path imagesFolder(const std::string& digest) const;

  // The stored result, its images' paths made absolute; none when absent,
  // unreadable or written by another phongcheck.
  [[nodiscard]] std::optional<CachedStep> find(const std::string& digest) const;
  // Keeps it (written whole or not at all) if its status is one kept; empty, or why not.
  [[nodiscard]] std::string store(const std::string& digest, const StepResult& step, const std::string& renderer) const;

  [[nodiscard]] static bool keeps(Status status);

 private:
  std::filesystem::path folder_;
  std::string salt_;
};

}  // namespace phongcheck
