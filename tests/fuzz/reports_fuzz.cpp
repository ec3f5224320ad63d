// The report writers on results holding any bytes (a step id, a reason, a
// diagnostic's file and message, a warning): the JSON always parses, the
// JUnit is always well-formed XML, and cleaned text is UTF-8 with no control
// character but newline and tab, and stays as it is when cleaned again.
// The worker's message: any bytes decode to a message or to nothing, never
// a crash; a step encoded and decoded encodes the same again.
#include "harness/core/clean_text.h"
#include "harness/report/json_report.h"
#include "harness/report/json_text.h"
#include "harness/report/junit_report.h"
#include "harness/worker/job_message.h"

#include <pugixml.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string cleaned = phongcheck::cleanText(bytes);
  if (phongcheck::cleanText(cleaned) != cleaned) std::abort();
  for (const char c : cleaned) {
    const auto b = static_cast<unsigned char>(c);
    if ((b < 0x20 && c != '\n' && c != '\t') || b == 0x7F) std::abort();
  }

  const std::size_t third = size / 3;
  phongcheck::RunResult run;
  phongcheck::StepResult step;
  step.id = bytes.substr(0, third);
  step.status = phongcheck::Status::Invalid;
  step.reason = bytes.substr(third, third);
  step.diagnostics.push_back({bytes.substr(0, third), 3, 1, phongcheck::Severity::Error, bytes.substr(2 * third), "glslang"});
  step.warnings.push_back(bytes);
  run.steps.push_back(step);
  run.status = step.status;

  const std::string json = phongcheck::jsonText(phongcheck::toJson(run), 2);
  if (nlohmann::json::parse(json, nullptr, false).is_discarded()) std::abort();
  pugi::xml_document doc;
  if (!doc.load_string(phongcheck::toJunitXml(run, "phongcheck").c_str())) std::abort();

  (void)phongcheck::decodeJobMessage(bytes);
  const std::string sent = phongcheck::encodeJobMessage({true, {step, bytes, nlohmann::json(bytes)}});
  const auto received = phongcheck::decodeJobMessage(sent);
  if (!received || !received->provisional || phongcheck::encodeJobMessage(*received) != sent) std::abort();
  return 0;
}
