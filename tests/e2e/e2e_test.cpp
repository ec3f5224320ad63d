// End-to-end cases as data: each folder in cases/ holds a case.toml naming
// the command's arguments and what must come out (exit code, step status,
// scene statuses, an exact diagnostic line, text on stdout or stderr), plus
// the shaders it uses. "@shaders/" in an argument is the bundled shaders'
// folder; other paths are relative to the case's folder, where it runs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path kCases = PHONGCHECK_TESTS_DIR "/e2e/cases";

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Outcome {
  int exit = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome runInFolder(const fs::path& folder, const std::vector<std::string>& args, const fs::path& scratch) {
  std::string command = "cd " + quoted(folder.string()) + " && " + quoted(PHONGCHECK_BINARY);
  for (const auto& a : args) command += " " + quoted(a);
  command += " >" + quoted((scratch / "out").string()) + " 2>" + quoted((scratch / "err").string());
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(scratch / "out");
  o.err = slurp(scratch / "err");
  return o;
}

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kCases))
    if (fs::exists(entry.path() / "case.toml")) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class EndToEnd : public ::testing::TestWithParam<std::string> {};

TEST_P(EndToEnd, BehavesAsTheCaseSays) {
  const fs::path folder = kCases / GetParam();
  const toml::table spec = toml::parse_file((folder / "case.toml").string());
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-e2e-" + GetParam() + "-" + std::to_string(::getpid()));
  fs::create_directories(scratch);

  std::vector<std::string> args;
  for (const auto& a : *spec["args"].as_array()) {
    std::string arg = a.value_or(std::string());
    if (arg.rfind("@shaders/", 0) == 0) arg = std::string(PHONGCHECK_SHADERS_DIR) + "/" + arg.substr(9);
    args.push_back(arg);
  }
  const bool wantsReport = spec.contains("status");
  const fs::path report = scratch / "report.json";
  if (wantsReport) args.insert(args.end(), {"--json", report.string()});

  const Outcome o = runInFolder(folder, args, scratch);
  const std::string context = "\n--- stdout\n" + o.out + "--- stderr\n" + o.err;
  EXPECT_EQ(o.exit, spec["exit"].value_or(-99)) << context;
  for (const auto& [key, text] : {std::pair{"stdout_contains", &o.out}, std::pair{"stderr_contains", &o.err}}) {
    const auto* wanted = spec[key].as_array();
    if (!wanted) continue;
    for (const auto& w : *wanted) {
      const std::string needle = w.value_or(std::string());
      EXPECT_NE(text->find(needle), std::string::npos) << key << ": " << needle << context;
    }
  }
  if (auto diagnostic = spec["diagnostic"].value<std::string>()) {
    EXPECT_NE(o.out.find("  " + *diagnostic), std::string::npos) << "missing diagnostic: " << *diagnostic << context;
  }
  if (wantsReport) {
    ASSERT_TRUE(fs::exists(report)) << context;
    const auto json = nlohmann::json::parse(slurp(report));
    EXPECT_EQ(json["tool"], "phongcheck");
    EXPECT_EQ(json["summary"]["status"], *spec["status"].value<std::string>()) << context;
    if (const auto* scenes = spec["scene_status"].as_table()) {
      for (const auto& [name, status] : *scenes) {
        bool found = false;
        for (const auto& s : json["steps"][0]["scenes"]) {
          if (s["name"] != std::string(name.str())) continue;
          found = true;
          EXPECT_EQ(s["status"], status.value_or(std::string())) << name.str() << context;
        }
        EXPECT_TRUE(found) << "no scene " << name.str();
      }
    }
  }
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Cases, EndToEnd, ::testing::ValuesIn(caseNames()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

}  // namespace
