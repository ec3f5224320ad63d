#include "harness/worker/job_message.h"

#include "harness/core/json_number.h"
#include "harness/pipeline/step_result_json.h"

namespace phongcheck {

std::string encodeJobMessage(const JobMessage& message) {
  nlohmann::ordered_json j{{"provisional", message.provisional},
                           {"renderer", message.result.renderer},
                           {"step", stepToJson(message.result.step)},
                           {"answer", message.result.answer}};
  nonFiniteAsStrings(j);
  // A byte that is not UTF-8 (a shader's, quoted by a compiler) is replaced, not a throw.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::optional<JobMessage> decodeJobMessage(std::string_view text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    JobMessage m;
    m.provisional = j.value("provisional", false);
    m.result.renderer = j.value("renderer", std::string());
    m.result.step = stepFromJson(j.at("step"));
    if (const auto a = j.find("answer"); a != j.end()) m.result.answer = *a;
    return m;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace phongcheck
