#include "harness/core/status.h"

namespace phongcheck {

std::string_view statusName(Status status) {
  switch (status) {
    case Status::Error: return "error";
    case Status::Crash: return "crash";
    case Status::Timeout: return "timeout";
    case Status::Invalid: return "invalid";
    case Status::Fail: return "fail";
    case Status::Pass: return "pass";
    case Status::Skipped: return "skipped";
  }
  return "error";
}

Status statusFrom(std::string_view name) {
  for (Status s : kAllStatuses)
    if (statusName(s) == name) return s;
  return Status::Error;
}

ExitCode exitCodeFor(Status runStatus) {
  if (runStatus == Status::Error) return ExitCode::InternalError;
  return passed(runStatus) ? ExitCode::AllPassed : ExitCode::SomeDidNotPass;
}

}  // namespace phongcheck
