// Result classes, kept apart (DESIGN.md "Results and exit codes"): a shader
// that fails is never confused with the harness breaking.
#pragma once

#include <optional>
#include <string_view>

namespace phongcheck {

// Declared most severe first; `worse` relies on that order.
enum class Status { Error, Crash, Timeout, Invalid, Fail, Pass, Skipped };

inline constexpr Status kAllStatuses[] = {Status::Error, Status::Crash, Status::Timeout, Status::Invalid,
                                          Status::Fail, Status::Pass, Status::Skipped};

[[nodiscard]] constexpr Status worse(Status a, Status b) { return int(a) < int(b) ? a : b; }
[[nodiscard]] std::string_view statusName(Status status);
// The status a name is (statusName's inverse); an unknown name is `error`.
[[nodiscard]] Status statusFrom(std::string_view name);
[[nodiscard]] constexpr bool passed(Status s) { return s == Status::Pass || s == Status::Skipped; }

// Process exit codes, the same for every command.
enum class ExitCode { AllPassed = 0, SomeDidNotPass = 1, BadUsage = 2, InternalError = 3 };
[[nodiscard]] ExitCode exitCodeFor(Status runStatus);

}  // namespace phongcheck
