// What a worker sends the parent for a job: one length-prefixed JSON
// message per result. The step travels in the JSON report's form
// (pipeline/step_result_json.h), so the two cannot drift; non-finite numbers
// as "nan", "inf", "-inf" (core/json_number.h), so nothing is lost on the
// way. A provisional message is a step's verdict, sent before its diagnosis
// starts: the diagnosis has a time limit of its own (worker_pool.h).
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace phongcheck {

struct JobResult {
  StepResult step;
  std::string renderer;  // the worker's renderer, when it made one
  // What a job other than a check sends back (a probe's values, what init
  // found): written by the job's own to_json, read by its from_json.
  nlohmann::json answer;
};

struct JobMessage {
  bool provisional = false;
  JobResult result;
};

[[nodiscard]] std::string encodeJobMessage(const JobMessage& message);
// std::nullopt: not a message (cut short, or not what a worker writes).
[[nodiscard]] std::optional<JobMessage> decodeJobMessage(std::string_view text);

// A job's answer as its own type (read by T's from_json); T{} when the worker
// sent none (it failed before it had one). Throws nlohmann::json::exception
// when it is not a T, which is this program's fault, not the input's.
template <typename T>
[[nodiscard]] T answerAs(const JobResult& result) {
  return result.answer.is_null() ? T{} : result.answer.get<T>();
}

}  // namespace phongcheck
