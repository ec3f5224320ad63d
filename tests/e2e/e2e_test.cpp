// End-to-end cases as data: each folder in cases/ holds a case.toml naming
// the command's arguments and what must come out (exit code, step status,
// scene statuses, an exact diagnostic line, text on stdout or stderr), plus
// the shaders it uses. "@shaders/" in an argument is the bundled shaders'
// folder, "@out/" a scratch folder for what the run writes; other paths are
// relative to the case's folder, where it runs. Optional keys: env (extra
// environment), step_status and scene_status (per id, from the JSON report),
// junit (the JUnit report at @out/r.xml must agree with the JSON one),
// diagnosis_contains (the first step's diagnosis), nan_pixels_at_least (the first step's), junit_contains, out_files (files the run must write under @out/),
// max_seconds (wall-clock bound on the whole run).
#include "harness/core/sanitizers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <pugixml.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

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

// Cases not about time get room: under ctest -j2 beside the mutation test,
// and under AddressSanitizer, everything runs several times slower than a
// step's default 5 s and a diagnosis's 30 s allow for. Cases about time set
// their own limits.
std::vector<std::string> withRoomToDiagnose(std::vector<std::string> args) {
  const auto given = [&](const char* option) { return std::find(args.begin(), args.end(), option) != args.end(); };
  const std::string command = args.empty() ? "" : args.front();
  const std::set<std::string> timed = {"check", "run", "stress", "probe", "init", "versions"};
  const std::set<std::string> diagnosing = {"check", "run", "stress", "versions"};
  const bool timeoutGiven = given("--timeout"), diagnosisTimeoutGiven = given("--diagnosis-timeout");
  if (timed.count(command) && !timeoutGiven) args.insert(args.end(), {"--timeout", phongcheck::kAddressSanitizer ? "60" : "30"});
  if (diagnosing.count(command) && !diagnosisTimeoutGiven)
    args.insert(args.end(), {"--diagnosis-timeout", phongcheck::kAddressSanitizer ? "240" : "60"});
  return args;
}

Outcome runInFolder(const fs::path& folder, const std::vector<std::string>& given, const fs::path& scratch,
                    const toml::table* env) {
  const std::vector<std::string> args = withRoomToDiagnose(given);
  std::string command = "cd " + quoted(folder.string()) + " && env";
  if (env)
    for (const auto& [k, v] : *env) command += " " + quoted(std::string(k.str()) + "=" + v.value_or(std::string()));
  command += " " + quoted(PHONGCHECK_BINARY);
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

// JUnit and JSON must tell the same story: one testcase per step, with a
// <failure> exactly for fail/invalid/timeout/crash, <error> for error,
// <skipped> for skipped, and the suite's counts summing up.
void expectJunitAgrees(const fs::path& file, const nlohmann::json& json, const toml::array* mustContain,
                       const std::string& context) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(file.c_str())) << "JUnit report missing or not XML" << context;
  const auto suite = doc.child("testsuites").child("testsuite");
  ASSERT_TRUE(suite) << context;
  int failures = 0, errors = 0, skipped = 0;
  std::size_t cases = 0;
  for (const auto& test : suite.children("testcase")) {
    const auto step = std::find_if(json["steps"].begin(), json["steps"].end(),
                                   [&](const auto& s) { return s["id"] == test.attribute("name").value(); });
    ASSERT_NE(step, json["steps"].end()) << test.attribute("name").value();
    const std::string status = (*step)["status"];
    const bool failed = status == "fail" || status == "invalid" || status == "timeout" || status == "crash";
    EXPECT_EQ(bool(test.child("failure")), failed) << status;
    EXPECT_EQ(bool(test.child("error")), status == "error") << status;
    EXPECT_EQ(bool(test.child("skipped")), status == "skipped") << status;
    failures += failed, errors += status == "error", skipped += status == "skipped";
    ++cases;
  }
  EXPECT_EQ(cases, json["steps"].size());
  EXPECT_EQ(suite.attribute("tests").as_int(), int(cases));
  EXPECT_EQ(suite.attribute("failures").as_int(), failures);
  EXPECT_EQ(suite.attribute("errors").as_int(), errors);
  EXPECT_EQ(suite.attribute("skipped").as_int(), skipped);
  if (mustContain) {
    const std::string text = slurp(file);
    for (const auto& w : *mustContain) {
      const std::string needle = w.value_or(std::string());
      EXPECT_NE(text.find(needle), std::string::npos) << needle << context;
    }
  }
}

class EndToEnd : public ::testing::TestWithParam<std::string> {};

// A case can only assert what the runner reads: an unknown key (a typo) is
// an error, not an assertion silently skipped.
const std::set<std::string> kCaseKeys = {"args", "exit", "status", "step_status", "scene_status", "diagnostic", "diagnosis_contains",
                                         "stdout_contains", "stdout_lacks", "stderr_contains", "junit", "junit_contains", "nan_pixels_at_least",
                                         "out_files", "max_seconds", "env", "not_under_asan"};
// What says why a run did not pass: a case with a non-zero exit asserts one.
const std::set<std::string> kReasonKeys = {"diagnostic", "diagnosis_contains", "stdout_contains", "stderr_contains", "junit_contains"};

TEST_P(EndToEnd, BehavesAsTheCaseSays) {
  const fs::path folder = kCases / GetParam();
  const toml::table spec = toml::parse_file((folder / "case.toml").string());
  bool saysWhy = false;
  for (const auto& [key, value] : spec) {
    EXPECT_TRUE(kCaseKeys.count(std::string(key.str()))) << "case.toml: unknown key '" << key.str() << "'";
    saysWhy = saysWhy || kReasonKeys.count(std::string(key.str()));
  }
  ASSERT_TRUE(spec["exit"].is_integer()) << "case.toml: exit is required";
  if (phongcheck::kAddressSanitizer) {
    if (auto why = spec["not_under_asan"].value<std::string>()) GTEST_SKIP() << *why;
  }
  EXPECT_TRUE(spec["exit"].value_or(0) == 0 || saysWhy)
      << "case.toml: a case with a non-zero exit must say why (diagnostic, diagnosis_contains, stdout_contains or stderr_contains)";
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-e2e-" + GetParam() + "-" + std::to_string(::getpid()));
  fs::create_directories(scratch);

  std::vector<std::string> args;
  for (const auto& a : *spec["args"].as_array()) {
    std::string arg = a.value_or(std::string());
    if (arg.rfind("@shaders/", 0) == 0) arg = std::string(PHONGCHECK_SHADERS_DIR) + "/" + arg.substr(9);
    if (arg.rfind("@out/", 0) == 0) arg = (scratch / arg.substr(5)).string();
    args.push_back(arg);
  }
  const bool wantsReport = spec.contains("status");
  const fs::path report = scratch / "report.json";
  if (wantsReport) args.insert(args.end(), {"--json", report.string()});

  const auto start = std::chrono::steady_clock::now();
  const Outcome o = runInFolder(folder, args, scratch, spec["env"].as_table());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string context = "\n--- stdout\n" + o.out + "--- stderr\n" + o.err;
  if (auto limit = spec["max_seconds"].value<double>()) {
    // Under AddressSanitizer starting the parent and each worker takes
    // seconds more (measured: a 3 s case took 3.5 s on a loaded machine);
    // that is the build's time, not the run's.
    const double slack = phongcheck::kAddressSanitizer ? 2.0 : 0.0;
    EXPECT_LT(seconds, *limit + slack) << context;
  }
  if (const auto* files = spec["out_files"].as_array()) {
    for (const auto& f : *files) {
      const std::string file = f.value_or(std::string());
      EXPECT_TRUE(fs::exists(scratch / file)) << file << context;
    }
  }
  EXPECT_EQ(o.exit, spec["exit"].value_or(-99)) << context;
  for (const auto& [key, text] : {std::pair{"stdout_contains", &o.out}, std::pair{"stderr_contains", &o.err}}) {
    const auto* wanted = spec[key].as_array();
    if (!wanted) continue;
    for (const auto& w : *wanted) {
      const std::string needle = w.value_or(std::string());
      EXPECT_NE(text->find(needle), std::string::npos) << key << ": " << needle << context;
    }
  }
  if (const auto* unwanted = spec["stdout_lacks"].as_array()) {
    for (const auto& w : *unwanted) {
      const std::string needle = w.value_or(std::string());
      EXPECT_EQ(o.out.find(needle), std::string::npos) << "stdout_lacks: " << needle << context;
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
    if (const auto* steps = spec["step_status"].as_table()) {
      ASSERT_EQ(json["steps"].size(), steps->size()) << context;
      for (const auto& [id, status] : *steps) {
        const auto step = std::find_if(json["steps"].begin(), json["steps"].end(), [&](const auto& s) { return s["id"] == std::string(id.str()); });
        ASSERT_NE(step, json["steps"].end()) << "no step " << id.str() << context;
        EXPECT_EQ((*step)["status"], status.value_or(std::string())) << id.str() << context;
      }
    }
    if (auto least = spec["nan_pixels_at_least"].value<int>()) {
      EXPECT_GE(json["steps"][0].value("nan_pixels", 0), *least) << context;
    }
    if (auto wanted = spec["diagnosis_contains"].value<std::string>()) {
      const std::string diagnosis = json["steps"][0].value("diagnosis", std::string());
      EXPECT_NE(diagnosis.find(*wanted), std::string::npos) << "diagnosis: " << diagnosis << context;
    }
    if (spec["junit"].value_or(false)) expectJunitAgrees(scratch / "r.xml", json, spec["junit_contains"].as_array(), context);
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

namespace {

bool anyProcessMentions(const std::string& needle) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0])) || name == std::to_string(::getpid())) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(needle) != std::string::npos) return true;
  }
  return false;
}

// A run killed while a worker spins in a shader leaves neither a report
// (written whole or not at all; a previous run's is removed when it starts)
// nor a worker (they die with the parent).
TEST(KilledRun, LeavesNoPartialReportAndNoWorker) {
  const fs::path folder = kCases / "run-endless-loop-times-out-and-run-goes-on";
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-killed-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string json = (scratch / "r.json").string(), junit = (scratch / "r.xml").string();
  std::ofstream(json) << "{\"stale\": true}";  // a previous run's reports: they must not pass for this run's
  std::ofstream(junit) << "<stale/>";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(127);
    execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "run", "submission", "--suite", "../../suites/two-steps.toml", "--timeout",
          "60", "--json", json.c_str(), "--junit", junit.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the good step is done, the bad one spins
  EXPECT_TRUE(anyProcessMentions(json)) << "the run should still be going";
  EXPECT_FALSE(fs::exists(json)) << "the previous run's report is still there while this run goes on";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(junit));
  EXPECT_FALSE(anyProcessMentions(json)) << "a worker outlived its parent";
  fs::remove_all(scratch);
}

// A step is printed as soon as it and those above it are done, not at the
// end of the run: with the second step spinning, the first one's line is
// on the terminal already (a run used to print nothing until it ended).
TEST(KilledRun, WhatFinishedIsPrintedBeforeTheRunEnds) {
  const fs::path from = kCases / "run-endless-loop-times-out-and-run-goes-on" / "submission";
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-streamed-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "submission");
  for (const char* f : {"1-normals.vert", "1-normals.frag", "forever.frag"}) fs::copy_file(from / f, scratch / "submission" / f);
  std::ofstream(scratch / "submission" / "phongcheck.toml")
      << "[step.\"a-normals\"]\nvertex = \"1-normals.vert\"\nfragment = \"1-normals.frag\"\n\n"
      << "[step.\"b-normals\"]\nvertex = \"1-normals.vert\"\nfragment = \"forever.frag\"\n";
  const std::string out = (scratch / "out").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(scratch.c_str()) != 0 || !std::freopen(out.c_str(), "w", stdout)) _exit(127);
    execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "run", "submission", "--suite", PHONGCHECK_TESTS_DIR "/e2e/suites/two-steps.toml",
          "--timeout", "60", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string seen;
  for (int i = 0; i < 100 && seen.find("a-normals") == std::string::npos; ++i) {  // up to 10 s, under AddressSanitizer too
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    seen = slurp(out);
  }
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the run should still be going";
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  EXPECT_NE(seen.find("a-normals"), std::string::npos) << seen;
  EXPECT_NE(seen.find("pass"), std::string::npos) << seen;
  EXPECT_EQ(seen.find("b-normals"), std::string::npos) << seen;
  fs::remove_all(scratch);
}

}  // namespace

namespace {

// A folder name with an escape sequence and a byte that is not UTF-8 reaches
// every report cleaned: the JUnit file is well-formed XML, the JSON parses,
// and the terminal gets no raw ESC (it lost both reports, exit 3, before).
TEST(Reports, ControlCharactersAndNonUtf8InAPathStayOutOfEveryReport) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-dirty-" + std::to_string(::getpid()));
  const fs::path folder = scratch / "bad\x1b[31m\xff" "dir";
  fs::create_directories(folder);
  fs::copy_file(fs::path(PHONGCHECK_SHADERS_DIR) / "1-normals.vert", folder / "n.vert");
  std::ofstream(folder / "n.frag") << "precision mediump float;\nvarying vec4 v_Color;\nvoid main() { gl_FragColor = v_Colour; }\n";
  const Outcome o = runInFolder(scratch, {"check", "--step", "1-normals", (folder / "n.vert").string(), (folder / "n.frag").string(),
                                          "--json", (scratch / "r.json").string(), "--junit", (scratch / "r.xml").string()},
                                scratch, nullptr);
  EXPECT_EQ(o.exit, 1) << o.out << o.err;
  EXPECT_EQ(o.out.find('\x1b'), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("bad\\x1B[31m\xEF\xBF\xBD" "dir/n.frag:3:30: error:"), std::string::npos) << o.out;
  const auto json = nlohmann::json::parse(slurp(scratch / "r.json"));
  EXPECT_EQ(json["steps"][0]["id"], "1-normals");
  EXPECT_EQ(json["steps"][0]["status"], "invalid");
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file((scratch / "r.xml").c_str()));
  EXPECT_EQ(slurp(scratch / "r.xml").find("&#27;"), std::string::npos);
  fs::remove_all(scratch);
}

// On a full disk the artifact PNGs were left empty or truncated and listed
// as written. Now each is written whole or not at all: what could not be
// written is a warning and is not listed. Needs a small tmpfs (root); skipped
// where mounting one is not allowed.
TEST(Artifacts, AFullDiskIsSaidAndNothingTruncatedIsListed) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-full-" + std::to_string(::getpid()));
  const fs::path disk = scratch / "disk";
  fs::create_directories(disk);
  if (std::system(("mount -t tmpfs -o size=40k tmpfs " + quoted(disk.string()) + " 2>/dev/null").c_str()) != 0) {
    fs::remove_all(scratch);
    GTEST_SKIP() << "cannot mount a tmpfs here";
  }
  const fs::path cases = kCases / "one-minus-normal-fails-with-pixel";
  const Outcome o = runInFolder(cases, {"check", "--step", "1-normals", "one-minus.vert", std::string(PHONGCHECK_SHADERS_DIR) + "/1-normals.frag",
                                        "--artifacts", disk.string(), "--json", (scratch / "r.json").string()},
                                scratch, nullptr);
  EXPECT_EQ(o.exit, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("artifacts: "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("(a full disk?)"), std::string::npos) << o.out;
  const auto json = nlohmann::json::parse(slurp(scratch / "r.json"));
  int listed = 0;
  for (const auto& scene : json["steps"][0]["scenes"]) {
    for (const auto& file : scene.value("artifacts", nlohmann::json::array())) {
      ++listed;
      EXPECT_GT(fs::file_size(file.get<std::string>()), 100u) << file;  // whole PNGs only
    }
  }
  EXPECT_GT(listed, 0);
  EXPECT_LT(listed, 6);  // the disk holds some, not all
  for (const auto& entry : fs::directory_iterator(disk)) EXPECT_NE(entry.path().filename().string()[0], '.') << "a temporary file was left";
  (void)std::system(("umount " + quoted(disk.string())).c_str());
  fs::remove_all(scratch);
}

std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The page of a failing check: each failing scene's three images embedded,
// the hostile comment text, the JSON report unchanged by --html, and the
// images' folder (the run's own, under $TMPDIR) gone after the run.
TEST(Html, AFailingCheckEmbedsEachFailingScenesImagesAndLeavesNoFileBehind) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-html-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "tmp");
  std::string frag = slurp(fs::path(PHONGCHECK_SHADERS_DIR) / "4-phong-specular.frag");
  const std::string correct = "reflect(-lightDirection, normal);";
  ASSERT_NE(frag.find(correct), std::string::npos);
  frag.replace(frag.find(correct), correct.size(), "reflect(lightDirection, normal); // </script><script>document.title='pwned'</script>");
  std::ofstream(scratch / "bad.frag") << frag;
  toml::table env{{"TMPDIR", (scratch / "tmp").string()}};
  const Outcome o = runInFolder(scratch, {"check", "--step", "4-phong-specular", std::string(PHONGCHECK_SHADERS_DIR) + "/phong.vert",
                                          "bad.frag", "--html", "r.html", "--json", "r.json"},
                                scratch, &env);
  EXPECT_EQ(o.exit, 1) << o.out << o.err;
  const std::string page = slurp(scratch / "r.html");
  const auto json = nlohmann::json::parse(slurp(scratch / "r.json"));
  std::size_t failing = 0;
  for (const auto& scene : json["steps"][0]["scenes"]) {
    failing += scene["status"] == "fail";
    EXPECT_FALSE(scene.contains("artifacts")) << "a file the run removed is listed";
  }
  EXPECT_GT(failing, 0u);
  EXPECT_EQ(occurrences(page, "src=\"data:image/png;base64,iVBORw0KGgo"), 3 * failing);  // PNG signatures, three per failing scene
  EXPECT_EQ(occurrences(page, "<details class=\"step\""), 1u);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_NE(page.find("// &lt;/script&gt;&lt;script&gt;document.title=&#39;pwned&#39;&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("class=\"line named\""), std::string::npos) << "the probed line is highlighted";
  EXPECT_FALSE(json["steps"][0].contains("checked_sources"));
  EXPECT_TRUE(fs::is_empty(scratch / "tmp")) << "the images' folder was left behind";
  fs::remove_all(scratch);
}

// With --artifacts as well, the images stay there and the JSON lists them.
TEST(Html, WithArtifactsTheImagesStayAndAreListed) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-html-art-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const Outcome o = runInFolder(kCases / "one-minus-normal-fails-with-pixel",
                                {"check", "--step", "1-normals", "one-minus.vert", std::string(PHONGCHECK_SHADERS_DIR) + "/1-normals.frag",
                                 "--html", (scratch / "r.html").string(), "--artifacts", (scratch / "img").string(), "--json",
                                 (scratch / "r.json").string()},
                                scratch, nullptr);
  EXPECT_EQ(o.exit, 1) << o.out << o.err;
  const auto json = nlohmann::json::parse(slurp(scratch / "r.json"));
  std::size_t listed = 0;
  for (const auto& scene : json["steps"][0]["scenes"])
    for (const auto& file : scene.value("artifacts", nlohmann::json::array())) listed += fs::exists(file.get<std::string>());
  EXPECT_GT(listed, 0u);
  EXPECT_EQ(occurrences(slurp(scratch / "r.html"), "src=\"data:image/png;base64,"), listed);
  fs::remove_all(scratch);
}

// A passing run's page: every step folded to its line.
TEST(Html, APassingRunFoldsEveryStep) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-html-pass-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const Outcome o = runInFolder(scratch, {"run", "--html", "r.html", "--json", "r.json"}, scratch, nullptr);
  EXPECT_EQ(o.exit, 0) << o.out << o.err;
  const std::string page = slurp(scratch / "r.html");
  const auto json = nlohmann::json::parse(slurp(scratch / "r.json"));
  EXPECT_EQ(occurrences(page, "<details class=\"step\""), json["steps"].size());
  EXPECT_EQ(occurrences(page, " open>"), 0u);
  EXPECT_EQ(occurrences(page, "data:image/png"), 0u);
  fs::remove_all(scratch);
}

// `watch` in the background, its output read as it comes: each test edits
// the files it watches and waits for the verdict.
class Watch : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("phongcheck-watch-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
    fs::copy_file(fs::path(PHONGCHECK_SHADERS_DIR) / "phong.vert", scratch_ / "phong.vert");
    fs::copy_file(fs::path(PHONGCHECK_SHADERS_DIR) / "4-phong-specular.frag", scratch_ / "lit.frag");
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(scratch_);
  }
  void start(const std::vector<std::string>& extra = {}) {
    // Absolute paths: the command line (a worker's too) names this test's own folder.
    std::vector<std::string> args{PHONGCHECK_BINARY, "watch", "--step", "4-phong-specular", (scratch_ / "phong.vert").string(), frag()};
    args.insert(args.end(), extra.begin(), extra.end());
    // A diagnosis under ASan takes many times its usual seconds.
    if (phongcheck::kAddressSanitizer && std::find(args.begin(), args.end(), "--timeout") == args.end())
      args.insert(args.end(), {"--timeout", "120"});
    std::ofstream(scratch_ / "out", std::ios::trunc);  // before the fork: a second start must not read the first one's checks
    pid_ = fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      if (chdir(scratch_.c_str()) != 0) _exit(127);
      const int out = ::open((scratch_ / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, 1), dup2(out, 2);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  // Waits until the output holds `count` final summary lines (one per
  // save; a failing step's first verdict, "(diagnosing…)", does not count).
  std::string waitForChecks(std::size_t count, double seconds = phongcheck::kAddressSanitizer ? 90 : 20) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::string out;
    while (std::chrono::steady_clock::now() < until) {
      out = slurp(scratch_ / "out");
      std::size_t summaries = 0;
      std::istringstream lines(out);
      for (std::string line; std::getline(lines, line);)
        for (const char* status : {"pass: ", "fail: ", "invalid: ", "timeout: ", "crash: ", "error: "})
          summaries += line.rfind(status, 0) == 0 && line.find("(diagnosing") == std::string::npos;
      if (summaries >= count) return out;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "no " << count << " checks within " << seconds << " s:\n" << out;
    return out;
  }
  void write(const std::string& file, const std::string& text) { std::ofstream(scratch_ / file) << text; }
  // Ctrl-C: watching stops with exit 0 and leaves no worker behind.
  void stop() {
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(scratch_ / "out");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(anyProcessMentions(scratch_.string())) << "a worker outlived watch";
    EXPECT_NE(slurp(scratch_ / "out").find("watch: stopped"), std::string::npos);
  }
  std::string lastCheck(const std::string& out) { return out.substr(out.rfind("] checked")); }
  std::string frag() const { return (scratch_ / "lit.frag").string(); }

  fs::path scratch_;
  pid_t pid_ = -1;
};

TEST_F(Watch, ASaveIsCheckedAgainAndASyntaxErrorAHalfWrittenOrADeletedFileDoNotStopIt) {
  const std::string good = slurp(scratch_ / "lit.frag");
  start();
  EXPECT_NE(lastCheck(waitForChecks(1)).find("4-phong-specular  pass"), std::string::npos);
  std::string wrong = good;
  wrong.replace(wrong.find("reflect(-lightDirection"), 23, "reflect(lightDirection");
  write("lit.frag", wrong);
  std::string check = lastCheck(waitForChecks(2));
  EXPECT_NE(check.find("(lit.frag changed)"), std::string::npos) << check;
  // The verdict first, then the finding.
  EXPECT_NE(check.find("4-phong-specular  fail     worst at ("), std::string::npos) << check;
  EXPECT_NE(check.find("fail: 1 step: 1 fail (diagnosing…)\n[") , std::string::npos) << check;
  EXPECT_NE(check.find("] diagnosed 1 step in "), std::string::npos) << check;
  EXPECT_NE(check.find("4-phong-specular  fail     looks like: R = reflect(L, N)"), std::string::npos) << check;
  write("lit.frag", good.substr(0, good.size() / 2));  // half written: the editor is still saving
  check = lastCheck(waitForChecks(3));
  EXPECT_NE(check.find("4-phong-specular  invalid  " + frag() + ":"), std::string::npos) << check;
  {
    std::ofstream rest(scratch_ / "lit.frag", std::ios::app);
    rest << good.substr(good.size() / 2);
  }
  EXPECT_NE(lastCheck(waitForChecks(4)).find("4-phong-specular  pass"), std::string::npos);
  fs::remove(scratch_ / "lit.frag");
  check = lastCheck(waitForChecks(5));
  EXPECT_NE(check.find("4-phong-specular  invalid  error: " + frag() + ": no such file"), std::string::npos) << check;
  write("lit.frag", good);
  EXPECT_NE(lastCheck(waitForChecks(6)).find("4-phong-specular  pass"), std::string::npos);
  stop();
}

// A shader that never finishes is that step's timeout; the next save is
// checked by a fresh worker.
TEST_F(Watch, AShaderThatHangsTimesOutAndWatchingGoesOn) {
  const std::string good = slurp(scratch_ / "lit.frag");
  start({"--timeout", phongcheck::kAddressSanitizer ? "20" : "1.5"});
  waitForChecks(1);
  // Hours of work in a loop llvmpipe runs (its bound under 32768; see the
  // run-endless-loop case): 256 sin() per iteration.
  std::string forever = "#define S c = fract(sin(c * 12.9898) * 43758.5453);\n#define S8 S S S S S S S S\n"
                        "#define S64 S8 S8 S8 S8 S8 S8 S8 S8\n" + good;
  forever.replace(forever.find("  gl_FragColor"), 0,
                  "  vec3 c = normal;\n  for (int i = 0; i < 30000; i++) { S64 S64 S64 S64 }\n  if (c.x > 2.0) discard;\n");
  write("lit.frag", forever);
  const std::string check = lastCheck(waitForChecks(2));
  EXPECT_NE(check.find("4-phong-specular  timeout"), std::string::npos) << check;
  write("lit.frag", good);
  EXPECT_NE(lastCheck(waitForChecks(3)).find("4-phong-specular  pass"), std::string::npos);
  stop();
}

// `watch --step` takes the page's options as `check` does: nine varyings
// pass WebGL's guaranteed eight only where --limit says the machine has more.
TEST_F(Watch, APageLimitOnTheCommandLineReachesTheCheck) {
  const fs::path nine = kCases / "webgl-limits-check-raises-on-its-command-line";
  fs::copy_file(nine / "nine.vert", scratch_ / "phong.vert", fs::copy_options::overwrite_existing);
  fs::copy_file(nine / "nine.frag", scratch_ / "lit.frag", fs::copy_options::overwrite_existing);
  start();
  std::string check = lastCheck(waitForChecks(1));
  EXPECT_NE(check.find("4-phong-specular  invalid"), std::string::npos) << check;
  stop();
  start({"--limit", "max_varying_vectors=15"});
  check = lastCheck(waitForChecks(1));
  EXPECT_EQ(check.find("invalid"), std::string::npos) << check;  // drawn and judged: a normals shader fails this step
  EXPECT_NE(check.find("4-phong-specular  fail"), std::string::npos) << check;
  stop();
}

// versions --git: the commits of a range are the versions, oldest first; a
// commit from before the manifest was added borrows the working tree's.
TEST(Versions, TheCommitsOfAGitRangeAreTheVersions) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-git-" + std::to_string(::getpid()));
  const fs::path lab = scratch / "repo" / "lab";
  fs::remove_all(scratch);
  fs::create_directories(lab);
  const fs::path saved = kCases / "versions-say-which-version-broke-a-step";
  const std::string git = "git -C " + quoted((scratch / "repo").string()) + " -c user.name=t -c user.email=t@t ";
  auto commit = [&](const fs::path& from, bool manifest, const std::string& message) {
    fs::copy_file(from / "PhongLab.js", lab / "PhongLab.js", fs::copy_options::overwrite_existing);
    if (manifest) fs::copy_file(from / "phongcheck.toml", lab / "phongcheck.toml", fs::copy_options::overwrite_existing);
    ASSERT_EQ(std::system((git + "add -A >/dev/null && " + git + "commit -q -m " + quoted(message)).c_str()), 0);
  };
  ASSERT_EQ(std::system(("git init -q " + quoted((scratch / "repo").string())).c_str()), 0);
  commit(saved / "ver1", false, "the lab, no manifest yet");
  commit(saved / "ver1", true, "manifest");
  commit(saved / "ver2BAD", true, "a brighter highlight");
  const Outcome o = runInFolder(lab, {"versions", "--git", "HEAD", "--json", (scratch / "v.json").string()}, scratch, nullptr);
  EXPECT_EQ(o.exit, 1) << o.out << o.err;  // the newest commit fails
  EXPECT_NE(o.out.find(": the working tree's is used for them)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("4 distinct programs to check, 2 the same as in an earlier version"), std::string::npos) << o.out;
  const auto json = nlohmann::json::parse(slurp(scratch / "v.json"));
  ASSERT_EQ(json["versions"].size(), 3u);
  const auto& specular = json["steps"][1];
  EXPECT_EQ(specular["id"], "4-phong-specular");
  EXPECT_EQ(specular["last_pass"], json["versions"][1]);
  EXPECT_EQ(specular["first_fail"], json["versions"][2]);
  ASSERT_EQ(specular["changes"].size(), 1u) << o.out;
  EXPECT_NE(specular["changes"][0]["diff"].get<std::string>().find("+  '  vec3 reflected = reflect(lightDirection, normal);"), std::string::npos);
  fs::remove_all(scratch);
}

// The README's Gradescope pair: run_autograder against a fake /autograder
// layout writes a results.json with the specification's fields, a test per
// step of the ladder, and the score their sum; a manifest that cannot be
// used still gives a results.json saying why.
TEST(Gradescope, RunAutograderWritesTheSpecificationsResults) {
  const fs::path root = fs::temp_directory_path() / ("phongcheck-gradescope-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "submission");
  for (const char* file : {"PhongLab.js", "phongcheck.toml"})
    fs::copy_file(kCases / "versions-say-which-version-broke-a-step" / "ver2BAD" / file, root / "submission" / file);
  const std::string script = std::string(PHONGCHECK_TESTS_DIR) + "/gradescope/run_autograder";
  const std::string env = "AUTOGRADER_ROOT=" + quoted(root.string()) + " PHONGCHECK=" + quoted(PHONGCHECK_BINARY) +
                          (phongcheck::kAddressSanitizer ? " PHONGCHECK_TIMEOUT=60" : "");
  ASSERT_EQ(std::system((env + " bash " + quoted(script) + " >/dev/null 2>&1").c_str()), 0);
  const auto results = nlohmann::json::parse(slurp(root / "results" / "results.json"));
  const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};
  ASSERT_TRUE(results["tests"].is_array());
  EXPECT_EQ(results["tests"].size(), 13u);  // every step of the ladder, mapped or not
  double sum = 0.0;
  for (const auto& t : results["tests"]) {
    EXPECT_TRUE(t["name"].is_string());
    EXPECT_TRUE(t["score"].is_number() && t["max_score"].is_number()) << t;
    EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed") << t;
    EXPECT_EQ(t["status"] == "passed", t["score"] == t["max_score"]) << t;
    EXPECT_TRUE(t["output"].is_string());
    EXPECT_TRUE(visibilities.count(t["visibility"].get<std::string>())) << t;
    sum += t["score"].get<double>();
    if (t["name"] == "4-phong-specular") {
      EXPECT_NE(t["output"].get<std::string>().find("reflect(L, N)"), std::string::npos) << t;
    }
  }
  EXPECT_EQ(sum, 1.0);  // 1-normals passes; 4-phong-specular fails; the rest are not mapped
  EXPECT_EQ(results["score"].get<double>(), sum);
  EXPECT_TRUE(results["execution_time"].is_number());
  EXPECT_TRUE(visibilities.count(results["visibility"].get<std::string>()));

  std::ofstream(root / "submission" / "phongcheck.toml") << "[step.\"1-normals\"]\nvertex = \"gone.vert\"\n";
  ASSERT_EQ(std::system((env + " bash " + quoted(script) + " >/dev/null 2>&1").c_str()), 0);
  const auto refused = nlohmann::json::parse(slurp(root / "results" / "results.json"));
  EXPECT_EQ(refused["score"], 0);
  EXPECT_NE(refused["output"].get<std::string>().find("phongcheck could not check this submission"), std::string::npos);
  fs::remove_all(root);
}

// `grade` on the class of five in tests/grade/class (its README says who
// is who), against the two-step suite.
class Grade : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("phongcheck-grade-" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
    fs::copy(PHONGCHECK_TESTS_DIR "/grade/class", scratch_ / "class", fs::copy_options::recursive);
    fs::remove(scratch_ / "class" / "README.md");
    unsetenv("GITHUB_ACTIONS");  // a test run under GitHub Actions sees what any other does
    unsetenv("GITHUB_STEP_SUMMARY");
  }
  void TearDown() override { fs::remove_all(scratch_); }
  // dan's endless loop costs one timeout per grading that checks it. At 2 s
  // a right submission's step once ran past it under a loaded ctest -j2,
  // and the sharded and whole gradings differed.
  static constexpr const char* kTimeout = phongcheck::kAddressSanitizer ? "8" : "4";
  Outcome grade(std::vector<std::string> extra) {
    std::vector<std::string> args = {"grade", "class", "--suite", PHONGCHECK_TESTS_DIR "/e2e/suites/two-steps.toml", "--timeout", kTimeout};
    args.insert(args.end(), extra.begin(), extra.end());
    return runInFolder(scratch_, args, scratch_, nullptr);
  }
  std::vector<std::string> lines(const fs::path& file) {
    std::vector<std::string> out;
    std::istringstream in(slurp(file));
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  fs::path scratch_;
};

TEST_F(Grade, AClassOfFiveGoesIntoEveryOutputAndARegradeChecksOnlyWhatChanged) {
  Outcome o = grade({"--out", "graded"});
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  const fs::path out = scratch_ / "graded";
  EXPECT_EQ(lines(out / "class.csv"), (std::vector<std::string>{
                                          "submission,manifest,a-normals,a-normals points,b-normals,b-normals points,total,out of",
                                          "ana,own,pass,1,pass,1,2,2",
                                          "ben,own,pass,1,fail,0,1,2",
                                          "cleo,own,invalid,0,invalid,0,0,2",
                                          "dan,own,timeout,0,pass,1,1,2",
                                          "eve,init,pass,1,pass,1,2,2",
                                      }));
  // ana's a-normals is ben's program, her b-normals dan's: each checked once.
  EXPECT_NE(o.out.find("7 programs to check, 0 steps from the cache, 2 the same program as another submission's"), std::string::npos) << o.out;
  for (const char* name : {"ana", "ben", "cleo", "dan", "eve"}) {
    const auto report = nlohmann::json::parse(slurp(out / "submissions" / name / "report.json"));
    EXPECT_EQ(report["steps"].size(), 2u) << name;
    EXPECT_NE(slurp(out / "submissions" / name / "report.html").find("<h1>phongcheck grade: <code>" + std::string(name)), std::string::npos) << name;
  }
  // eve's manifest is init's, kept with the reports; her folder is left as it was.
  EXPECT_FALSE(fs::exists(scratch_ / "class" / "eve" / "phongcheck.toml"));
  EXPECT_NE(slurp(out / "submissions" / "eve" / "phongcheck.toml").find("# verified: passes a-normals"), std::string::npos);
  const auto json = nlohmann::json::parse(slurp(out / "class.json"));
  ASSERT_EQ(json["submissions"].size(), 5u);
  EXPECT_NE(json["submissions"][4]["note"].get<std::string>().find("init wrote submissions/eve/phongcheck.toml: 2 steps verified by rendering, 0 guessed"),
            std::string::npos) << json["submissions"][4];
  EXPECT_EQ(json["submissions"][2]["steps"][0]["reason"], "the shaders do not compile or link (glslang)");
  const std::string html = slurp(out / "class.html");
  EXPECT_NE(html.find("<a href=\"submissions/ben/report.html#step-1\">"), std::string::npos);
  // b-normals: ben's fail and cleo's unmapped step, each its own cause.
  EXPECT_NE(html.find("<li>1 of 2: fail, no finding named a cause — <a href=\"submissions/ben/report.html#step-1\">ben</a></li>"), std::string::npos);
  EXPECT_NE(html.find("<li>1 of 2: invalid: the manifest maps no shaders to this step — <a href=\"submissions/cleo/report.html#step-1\">cleo</a></li>"),
            std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);

  // ben fixes his normal: only his program and dan's timeout (never kept) are checked again.
  std::ofstream(scratch_ / "class" / "ben" / "flipped.vert") << slurp(scratch_ / "class" / "ana" / "normals.vert") << "// fixed\n";
  o = grade({"--out", "graded"});
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("2 programs to check, 7 steps from the cache, 0 the same program"), std::string::npos) << o.out;
  for (const char* line : {"ana: 2 of 2 points (2 pass) [0 checked now, 2 from the cache]", "ben: 2 of 2 points (2 pass) [1 checked now, 1 from the cache]",
                           "cleo: 0 of 2 points (2 invalid) [0 checked now, 1 from the cache]",
                           "dan: 1 of 2 points (1 timeout, 1 pass) [1 checked now, 1 from the cache]",
                           "eve: 2 of 2 points (2 pass) [0 checked now, 2 from the cache]; manifest written by init"})
    EXPECT_NE(o.out.find(std::string(line) + "\n"), std::string::npos) << line << "\n" << o.out;
  EXPECT_EQ(lines(out / "class.csv")[2], "ben,own,pass,1,pass,1,2,2");
}

TEST_F(Grade, TwoShardsMergedAreTheUnshardedOutputByteForByte) {
  ASSERT_EQ(grade({"--out", "whole"}).exit, 0);
  Outcome o = grade({"--out", "s1", "--shard", "1/2"});
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("grading 3 submissions of class (shard 1/2 of 5)"), std::string::npos) << o.out;
  ASSERT_EQ(grade({"--out", "s2", "--shard", "2/2"}).exit, 0);
  o = runInFolder(scratch_, {"merge", "s1", "--out", "half"}, scratch_, nullptr);
  EXPECT_EQ(o.exit, 2);
  EXPECT_NE(o.err.find("shard 2/2 is missing"), std::string::npos) << o.err;
  o = runInFolder(scratch_, {"merge", "s2", "s1", "--out", "merged"}, scratch_, nullptr);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  for (const char* file : {"class.csv", "class.json", "class.html"})
    EXPECT_EQ(slurp(scratch_ / "merged" / file), slurp(scratch_ / "whole" / file)) << file;
  auto reports = [](const fs::path& root) {
    std::set<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(root / "submissions")) files.insert(fs::relative(e.path(), root).string());
    return files;
  };
  EXPECT_EQ(reports(scratch_ / "merged"), reports(scratch_ / "whole"));
  EXPECT_EQ(reports(scratch_ / "merged").size(), 5u + 11u);  // five folders, two reports each, eve's manifest
  // A shard's class.json edited to name a path: refused, nothing copied out of the output.
  std::string edited = slurp(scratch_ / "s1" / "class.json");
  ASSERT_NE(edited.find("\"name\": \"ana\""), std::string::npos);
  edited.replace(edited.find("\"name\": \"ana\""), 13, "\"name\": \"../x\"");
  std::ofstream(scratch_ / "s1" / "class.json") << edited;
  o = runInFolder(scratch_, {"merge", "s1", "s2", "--out", "edited"}, scratch_, nullptr);
  EXPECT_EQ(o.exit, 2);
  EXPECT_NE(o.err.find("'../x' is not a submission folder's name"), std::string::npos) << o.err;
}

// Under GitHub Actions a run annotates the student's line and appends a job
// summary; --codequality writes GitLab's report; --points weighs the
// Gradescope tests. cleo's vertex shader lacks a semicolon at line 8.
TEST_F(Grade, CiAnnotationsCodeQualityAndPointsOnRun) {
  std::ofstream(scratch_ / "summary.md") << "earlier step's summary\n";
  std::ofstream(scratch_ / "course.toml") << "[points]\n\"b-normals\" = 2\n";
  const std::string suite = PHONGCHECK_TESTS_DIR "/e2e/suites/two-steps.toml";
  const std::string env = "GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY=" + quoted((scratch_ / "summary.md").string()) + " ";
  const std::string command = "cd " + quoted(scratch_.string()) + " && env " + env + quoted(PHONGCHECK_BINARY) + " run class/cleo --require all --suite " +
                              quoted(suite) + " --codequality cq.json --gradescope gs.json --points course.toml >stdout 2>stderr";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string out = slurp(scratch_ / "stdout");
  EXPECT_NE(out.find("\n::error file=class/cleo/shader.vert,line=8,"), std::string::npos) << out;
  EXPECT_NE(out.find("\n::error title=phongcheck b-normals::invalid: the manifest maps no shaders to this step"), std::string::npos) << out;
  const std::string summary = slurp(scratch_ / "summary.md");
  EXPECT_EQ(summary.rfind("earlier step's summary\n", 0), 0u) << summary;
  EXPECT_NE(summary.find("| a-normals | invalid | the shaders do not compile or link (glslang) |"), std::string::npos) << summary;
  const auto cq = nlohmann::json::parse(slurp(scratch_ / "cq.json"));
  ASSERT_TRUE(cq.is_array());
  ASSERT_GE(cq.size(), 2u);
  EXPECT_EQ(cq[0]["location"]["path"], "class/cleo/shader.vert");
  EXPECT_EQ(cq[0]["location"]["lines"]["begin"], 8);
  const auto gs = nlohmann::json::parse(slurp(scratch_ / "gs.json"));
  ASSERT_EQ(gs["tests"].size(), 2u);
  EXPECT_EQ(gs["tests"][0]["max_score"], 1.0);
  EXPECT_EQ(gs["tests"][1]["max_score"], 2.0);
  // Outside GitHub Actions, nothing of it.
  const Outcome plain = runInFolder(scratch_, {"run", "class/cleo", "--suite", suite}, scratch_, nullptr);
  EXPECT_EQ(plain.out.find("::error"), std::string::npos) << plain.out;
}

// On a terminal (a pseudo-terminal made by script(1)) statuses are coloured
// and a grading longer than a second shows a progress line; NO_COLOR turns
// the colour off; in a pipe (every other test) there is neither.
TEST_F(Grade, ColourAndProgressOnATerminalOnly) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) to make a terminal";
  auto onTerminal = [&](const std::string& env, const std::string& args) {
    const std::string inner = "env " + env + " " + quoted(PHONGCHECK_BINARY) + " " + args;
    const std::string command = "cd " + quoted(scratch_.string()) + " && script -qec " + quoted(inner) + " /dev/null >terminal 2>&1";
    (void)std::system(command.c_str());
    return slurp(scratch_ / "terminal");
  };
  const std::string suite = quoted(PHONGCHECK_TESTS_DIR "/e2e/suites/two-steps.toml");
  const std::string coloured = onTerminal("TERM=xterm", "run class/ben --suite " + suite);
  EXPECT_NE(coloured.find("\033[32mpass    \033[0m"), std::string::npos) << coloured;
  EXPECT_NE(coloured.find("\033[31mfail    \033[0m"), std::string::npos) << coloured;
  const std::string plain = onTerminal("TERM=xterm NO_COLOR=1", "run class/ben --suite " + suite);
  EXPECT_EQ(plain.find('\033'), std::string::npos) << plain;
  EXPECT_NE(plain.find("fail"), std::string::npos) << plain;
  // dan's endless loop holds the grading past a second: the progress line shows, then is blanked.
  const std::string grading = onTerminal("TERM=xterm", "grade class --out graded --suite " + suite + " --jobs 1 --timeout " + kTimeout);
  EXPECT_NE(grading.find("\r[#"), std::string::npos) << grading;
  EXPECT_NE(grading.find("checking programs: "), std::string::npos) << grading;
  const Outcome piped = grade({"--out", "graded"});
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
  EXPECT_EQ(piped.out.find('\033'), std::string::npos);
}

// A loop of symbolic links and a 300-byte file name in a manifest threw out
// of std::filesystem (exit 3, "internal error"): now exit 2 at the line.
TEST(Manifest, PathsThatCannotBeResolvedAreUsageErrorsAtTheirLine) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-paths-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "sub");
  fs::create_symlink("loop-b.vert", scratch / "sub" / "loop-a.vert");
  fs::create_symlink("loop-a.vert", scratch / "sub" / "loop-b.vert");
  const std::string longName(300, 'n');
  std::ofstream(scratch / "sub" / "phongcheck.toml") << "[step.\"1-normals\"]\nvertex = \"loop-a.vert\"\nfragment = \"" << longName
                                                     << ".frag\"\n";
  const Outcome o = runInFolder(scratch, {"run", "sub"}, scratch, nullptr);
  EXPECT_EQ(o.exit, 2) << o.out << o.err;
  EXPECT_NE(o.err.find("phongcheck.toml:2:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("vertex 'loop-a.vert': Too many levels of symbolic links"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("phongcheck.toml:3:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("File name too long"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
  // A pipe named as a shader would block the read: it is said what it is, at its line.
  ASSERT_EQ(::mkfifo((scratch / "sub" / "pipe.frag").c_str(), 0600), 0);
  std::ofstream(scratch / "sub" / "phongcheck.toml") << "[step.\"1-normals\"]\nvertex = \"pipe.frag\"\nfragment = \"pipe.frag\"\n";
  const Outcome pipe = runInFolder(scratch, {"run", "sub"}, scratch, nullptr);
  EXPECT_EQ(pipe.exit, 2) << pipe.out << pipe.err;
  EXPECT_NE(pipe.err.find("phongcheck.toml:2:10: error: vertex 'pipe.frag' is not a regular file (a pipe or a device?)"), std::string::npos)
      << pipe.err;
  fs::remove_all(scratch);
}

// An 82 MB manifest was parsed for 28 s and then called a timeout; past
// 1 MiB a manifest is refused at once.
TEST(Manifest, OneLargerThanAMebibyteIsRefusedAtOnce) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-big-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "big");
  {
    std::ofstream out(scratch / "big" / "phongcheck.toml");
    out << "[set]\n";
    for (int i = 0; i < 100000; ++i) out << "u_switch" << i << " = 1\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = runInFolder(scratch, {"run", "big"}, scratch, nullptr);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(o.exit, 2) << o.out << o.err;
  EXPECT_NE(o.err.find("phongcheck.toml: error: larger than 1 MiB"), std::string::npos) << o.err;
  fs::remove_all(scratch);
}

}  // namespace

namespace {

// `phongcheck init` on a course project writes a manifest that `run` passes,
// and will not write over it a second time without --force.
TEST(Init, WritesAManifestThatRunPasses) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "project");
  fs::copy_file(kCases / "js-course-project-across-the-ladder" / "project" / "ProjC.js", scratch / "project" / "ProjC.js");
  const Outcome init = runInFolder(scratch, {"init", "project"}, scratch, nullptr);
  ASSERT_EQ(init.exit, 0) << init.out << init.err;
  EXPECT_NE(init.out.find("ProjC.js:VBObox2.VERT_SRC"), std::string::npos) << init.out;
  EXPECT_NE(init.out.find("switch u_isBlinn (0, 1)"), std::string::npos) << init.out;
  EXPECT_NE(init.out.find("7 steps verified by rendering, 0 guessed"), std::string::npos) << init.out;
  const std::string manifest = slurp(scratch / "project" / "phongcheck.toml");
  for (const char* step : {"3-specular", "3-diffuse", "4-phong-specular", "4-blinn-phong", "5-emissive"}) {
    EXPECT_NE(manifest.find(std::string("[step.\"") + step + "\"]"), std::string::npos) << step << "\n" << manifest;
  }
  EXPECT_NE(manifest.find("set = { u_isBlinn = 1 }"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("# verified: passes 4-blinn-phong (front) with u_isBlinn = 1"), std::string::npos) << manifest;
  const Outcome run = runInFolder(scratch, {"run", "project"}, scratch, nullptr);
  EXPECT_EQ(run.exit, 0) << run.out << run.err;
  const Outcome again = runInFolder(scratch, {"init", "project"}, scratch, nullptr);
  EXPECT_EQ(again.exit, 2);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(scratch / "project" / "phongcheck.toml"), manifest);
  fs::remove_all(scratch);
}

// What init does not read it lists, saying why (a file past 1 MiB, a
// minified bundle), instead of skipping it in silence; and a file name
// holding a quote and a backslash is escaped in the manifest it writes, so
// the manifest parses and names that very file.
TEST(Init, ListsWhatItDoesNotReadAndEscapesNamesInTheManifest) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-hostile-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "project");
  const std::string odd = "my \"odd\" \\ shaders.js";
  fs::copy_file(kCases / "js-course-project-across-the-ladder" / "project" / "ProjC.js", scratch / "project" / odd);
  {
    std::ofstream big(scratch / "project" / "big.js");
    big << "var VSHADER = 'void main() {}';\n" << std::string(std::size_t(3) << 19, ' ') << "\n";  // 1.5 MiB
    std::ofstream bundle(scratch / "project" / "bundle.min.js");
    for (int i = 0; i < 40; ++i) bundle << "var a" << i << "='" << std::string(900, 'x') << "';\n";
  }
  const Outcome init = runInFolder(scratch, {"init", "project"}, scratch, nullptr);
  ASSERT_EQ(init.exit, 0) << init.out << init.err;
  EXPECT_NE(init.out.find("big.js: not read"), std::string::npos) << init.out;
  EXPECT_NE(init.out.find("bundle.min.js: not read: its lines average over 500 characters"), std::string::npos) << init.out;
  const auto manifest = toml::parse_file((scratch / "project" / "phongcheck.toml").string());
  const auto vertex = manifest["step"]["4-phong-specular"]["vertex"].value<std::string>();
  ASSERT_TRUE(vertex) << slurp(scratch / "project" / "phongcheck.toml");
  EXPECT_EQ(vertex->substr(0, odd.size()), odd) << *vertex;
  fs::remove_all(scratch);
}

// Inputs no convention names: init offers only quantities of their type
// (a mat4 is offered matrices), and `run` says where to bind them — [bind]
// in phongcheck.toml, not --bind, which run does not take — once per run,
// with the sources each step checked.
TEST(Init, OffersQuantitiesOfAnInputsTypeAndRunSaysWhereToBindIt) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-unplaced-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "project");
  std::ofstream(scratch / "project" / "lab.js") << R"(// Per-pixel Phong with two inputs of the student's own.
var VSHADER = `
attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
uniform mat4 u_objectToWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec4 spare = u_objectToWorld * a_Position;  // 0 when nothing is sent
  gl_Position = u_MvpMatrix * a_Position + vec4(0.0, 0.0, 0.0, spare.w);
  v_Position = vec3(u_ModelMatrix * a_Position);
  v_Normal = vec3(u_NormalMatrix * a_Normal);
}`;
var FSHADER = `
precision highp float;
uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff, u_Lamp0Spec;
uniform vec3 u_Ka, u_Kd, u_Ks;
uniform float u_Kshiny;
uniform float u_exposure;
uniform vec3 u_eyePosWorld;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  vec3 N = normalize(v_Normal);
  vec3 L = normalize(u_Lamp0Pos - v_Position);
  vec3 V = normalize(u_eyePosWorld - v_Position);
  float spec = pow(max(dot(reflect(-L, N), V), 0.0), u_Kshiny);
  vec3 c = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0) + u_Lamp0Spec * u_Ks * spec;
  gl_FragColor = vec4(c * (1.0 + u_exposure), 1.0);
}`;
)";
  const Outcome init = runInFolder(scratch, {"init", "project"}, scratch, nullptr);
  ASSERT_EQ(init.exit, 0) << init.out << init.err;
  const std::string manifest = slurp(scratch / "project" / "phongcheck.toml");
  auto commentOf = [&](const std::string& name) {
    const auto at = manifest.find("# \"" + name + "\" = \"\"");
    return at == std::string::npos ? std::string() : manifest.substr(at, manifest.find('\n', at) - at);
  };
  const std::string matrix = commentOf("u_objectToWorld"), scalar = commentOf("u_exposure");
  ASSERT_NE(matrix, "") << manifest;
  const auto offered = matrix.find("# mat4; ");
  ASSERT_NE(offered, std::string::npos) << matrix;
  // "perhaps A, B" or "one of A, B, …": every quantity offered is a matrix.
  std::string list = matrix.substr(offered + 8);
  for (const char* lead : {"perhaps ", "one of "})
    if (list.rfind(lead, 0) == 0) list = list.substr(std::string(lead).size());
  int quantities = 0;
  for (std::size_t at = 0; at < list.size(); ++quantities) {
    const std::size_t end = std::min(list.find(", ", at), list.size());
    EXPECT_NE(list.substr(at, end - at).find("_from_"), std::string::npos) << matrix;
    at = end + 2;
  }
  EXPECT_GT(quantities, 0) << matrix;
  ASSERT_NE(scalar, "") << manifest;
  EXPECT_NE(scalar.find("# float"), std::string::npos) << scalar;
  EXPECT_EQ(scalar.find("_from_"), std::string::npos) << scalar;  // never a matrix for a float

  const Outcome run = runInFolder(scratch, {"run", "project"}, scratch, nullptr);
  EXPECT_EQ(run.exit, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("checked lab.js:VSHADER + lab.js:FSHADER"), std::string::npos) << run.out;
  const std::string advice = "bind it under [bind] in phongcheck.toml: \"u_exposure\" = \"QUANTITY\"";
  const auto first = run.out.find(advice);
  EXPECT_NE(first, std::string::npos) << run.out;
  EXPECT_EQ(run.out.find(advice, first + 1), std::string::npos) << "said twice:\n" << run.out;
  EXPECT_NE(run.out.find("warnings as for a step above)"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("--bind"), std::string::npos) << run.out;
  fs::remove_all(scratch);
}

// A light flag bound by its name is tried at 0 on a render that passed: the
// manifest says it switches the light only when the image changed, and
// says it is bound by name only when it did not (u_isLit gates nothing here).
TEST(Init, ALightFlagIsVerifiedToSwitchTheLight) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-flags-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  for (const char* flag : {"gates", "ignored"}) {
    const bool gates = std::string(flag) == "gates";
    fs::create_directories(scratch / flag);
    std::ofstream(scratch / flag / "lit.vert") << R"(attribute vec4 a_Position;
attribute vec4 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_ModelMatrix;
uniform mat4 u_NormalMatrix;
varying vec3 v_Position;
varying vec3 v_Normal;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Position = (u_ModelMatrix * a_Position).xyz;
  v_Normal = (u_NormalMatrix * a_Normal).xyz;
}
)";
    std::ofstream(scratch / flag / "lit.frag") << "precision highp float;\n"
                                                 "uniform vec3 u_Lamp0Pos, u_Lamp0Amb, u_Lamp0Diff;\n"
                                                 "uniform vec3 u_Ka, u_Kd;\n"
                                                 "uniform bool u_isLit;\n"
                                                 "varying vec3 v_Position;\n"
                                                 "varying vec3 v_Normal;\n"
                                                 "void main() {\n"
                                                 "  vec3 N = normalize(v_Normal);\n"
                                                 "  vec3 L = normalize(u_Lamp0Pos - v_Position);\n"
                                                 "  vec3 c = u_Lamp0Amb * u_Ka + u_Lamp0Diff * u_Kd * max(dot(N, L), 0.0);\n"
                                              << (gates ? "  if (!u_isLit) c = vec3(0.0);\n" : "  if (u_isLit && c.r > 10.0) c = vec3(1.0);\n")
                                              << "  gl_FragColor = vec4(c, 1.0);\n}\n";
    const Outcome init = runInFolder(scratch, {"init", flag}, scratch, nullptr);
    ASSERT_EQ(init.exit, 0) << init.out << init.err;
    const std::string manifest = slurp(scratch / flag / "phongcheck.toml");
    const std::string verified = "so it switches that light", byName = "bound by its name only: at 0 the render of";
    EXPECT_EQ(manifest.find(verified) != std::string::npos, gates) << manifest;
    EXPECT_EQ(manifest.find(byName) != std::string::npos, !gates) << manifest;
    EXPECT_NE(init.out.find("u_isLit = light[0].enabled: "), std::string::npos) << init.out;
  }
  fs::remove_all(scratch);
}

TEST(Init, FolderWithoutShadersIsUsageError) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-empty-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "empty");
  const Outcome o = runInFolder(scratch, {"init", "empty"}, scratch, nullptr);
  EXPECT_EQ(o.exit, 2);
  EXPECT_NE(o.err.find("no shader found in empty"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(scratch / "empty" / "phongcheck.toml"));
  fs::remove_all(scratch);
}

}  // namespace

namespace {

// `phongcheck probe`: the student's values at a pixel beside the reference's.
nlohmann::json probeJson(const std::vector<std::string>& extra, const fs::path& scratch, Outcome& o) {
  std::vector<std::string> args{"probe", "--step", "4-phong-specular", std::string(PHONGCHECK_SHADERS_DIR) + "/phong.vert"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--json", (scratch / "probe.json").string()});
  o = runInFolder(scratch, args, scratch, nullptr);
  return fs::exists(scratch / "probe.json") ? nlohmann::json::parse(slurp(scratch / "probe.json")) : nlohmann::json();
}

const nlohmann::json* referenceValue(const nlohmann::json& j, const std::string& name, const std::string& space) {
  for (const auto& v : j["reference"])
    if (v["name"] == name && v["space"] == space) return &v["value"];
  return nullptr;
}

class Probe : public ::testing::Test {
 protected:
  fs::path scratch = fs::temp_directory_path() / ("phongcheck-probe-" + std::to_string(::getpid()));
  std::string bundledFrag = std::string(PHONGCHECK_SHADERS_DIR) + "/4-phong-specular.frag";
  void SetUp() override { fs::create_directories(scratch); }
  void TearDown() override { fs::remove_all(scratch); }
};

TEST_F(Probe, BundledShadersNLAndNDotLAgreeWithTheReference) {
  // The renderer matches the reference to ~1e-5; the probe reads floats back.
  for (const auto& [expr, name, space] : {std::tuple{"normal", "N", "world"}, std::tuple{"lightDirection", "L", "world"},
                                          std::tuple{"dot(normal, lightDirection)", "N·L", ""}}) {
    Outcome o;
    const auto j = probeJson({bundledFrag, "--expr", expr, "--pixel", "96,80"}, scratch, o);
    ASSERT_EQ(o.exit, 0) << o.out << o.err;
    const auto* want = referenceValue(j, name, space);
    ASSERT_NE(want, nullptr) << name;
    ASSERT_EQ(j["probe"]["value"].size(), want->size()) << expr;
    for (std::size_t i = 0; i < want->size(); ++i) EXPECT_NEAR(j["probe"]["value"][i].get<double>(), (*want)[i].get<double>(), 1e-4) << expr;
    EXPECT_NE(o.out.find("= yours"), std::string::npos) << o.out;
  }
}

TEST_F(Probe, AVertexValueTravelsThroughAVarying) {
  Outcome o;
  const auto j = probeJson({bundledFrag, "--expr", "a_Normal.xyz", "--pixel", "96,80"}, scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_EQ(j["probe"]["stage"], "vertex");
  const auto* want = referenceValue(j, "N", "model");
  ASSERT_NE(want, nullptr);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(j["probe"]["value"][i].get<double>(), (*want)[i].get<double>(), 1e-4);
}

TEST_F(Probe, ALineOfAHelperFunctionIsProbedWhereMainCallsIt) {
  // The course's struct style keeps the lighting in a helper: a probe there
  // cannot return from main, and keeps the line's first pass instead.
  std::ofstream(scratch / "helper.frag") << "precision highp float;\n"
                                            "uniform vec3 u_Lamp0Pos;\n"
                                            "varying vec3 v_Position;\n"
                                            "varying vec3 v_Normal;\n"
                                            "float lit(vec3 normal, vec3 towardsLight) {\n"
                                            "  float nDotL = max(dot(normal, towardsLight), 0.0);\n"
                                            "  return nDotL;\n"
                                            "}\n"
                                            "void main() {\n"
                                            "  vec3 N = normalize(v_Normal);\n"
                                            "  gl_FragColor = vec4(vec3(lit(N, normalize(u_Lamp0Pos - v_Position))), 1.0);\n"
                                            "}\n";
  Outcome o;
  const auto j = probeJson({(scratch / "helper.frag").string(), "--expr", "normal", "--at", "6", "--pixel", "96,80"}, scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  const auto* want = referenceValue(j, "N", "world");
  ASSERT_NE(want, nullptr);
  ASSERT_EQ(j["probe"]["value"].size(), 3u) << j.dump();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(j["probe"]["value"][i].get<double>(), (*want)[i].get<double>(), 1e-4);
}

TEST_F(Probe, AForgottenRenormalisationShowsInLengthN) {
  // Between vertices the interpolated unit normals are shorter than 1.
  std::string frag = slurp(bundledFrag);
  frag.replace(frag.find("vec3 normal = normalize(v_Normal);"), std::string("vec3 normal = normalize(v_Normal);").size(), "vec3 normal = v_Normal;");
  std::ofstream(scratch / "norenorm.frag") << frag;
  Outcome o;
  const auto j = probeJson({(scratch / "norenorm.frag").string(), "--expr", "length(normal)", "--pixel", "70,70"}, scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_LT(j["probe"]["value"][0].get<double>(), 0.99);
}

TEST_F(Probe, AllPixelsGiveAValueImageAHeatMapAndEveryPixelInTheJson) {
  Outcome o;
  const auto j = probeJson({bundledFrag, "--expr", "dot(normal, lightDirection)", "--all", "--artifacts", (scratch / "img").string()},
                           scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_TRUE(fs::exists(scratch / "img" / "probe-4-phong-specular-front.exr"));
  EXPECT_TRUE(fs::exists(scratch / "img" / "probe-4-phong-specular-front.heat.png"));
  ASSERT_EQ(j["pixels"].size(), 192u * 192u);
  // Unclamped N·L everywhere the sphere is: the whole region agrees with the reference's.
  EXPECT_EQ(j["compared_with"]["name"], "N·L");
  EXPECT_EQ(j["compared_with"]["agreeing_pixels"], j["compared_with"]["covered_pixels"]);
  EXPECT_GT(j["compared_with"]["covered_pixels"].get<int>(), 10000);
  const auto& centre = j["pixels"][96 * 192 + 96];
  EXPECT_EQ(centre["x"], 96);
  EXPECT_EQ(centre["y"], 96);
  EXPECT_NEAR(centre["value"][0].get<double>(), centre["reference"][0].get<double>(), 1e-4);
}

TEST_F(Probe, InfAndNanAreToldApart) {
  // 1/+0 is +Inf; normalize of a zero vector is NaN on llvmpipe.
  Outcome o;
  (void)probeJson({bundledFrag, "--expr", "1.0 / (0.0 * length(v_Normal))"}, scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("yours:     inf"), std::string::npos) << o.out;
  (void)probeJson({bundledFrag, "--expr", "normalize(v_Normal * 0.0)"}, scratch, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("yours:     (nan, nan, nan)"), std::string::npos) << o.out;
}

TEST_F(Probe, ARegionOutsideTheImageIsInvalid) {
  Outcome o;
  (void)probeJson({bundledFrag, "--expr", "normal", "--region", "180,180,40,40"}, scratch, o);
  EXPECT_EQ(o.exit, 1);
  EXPECT_NE(o.out.find("region outside the 192x192 image"), std::string::npos) << o.out;
}

TEST_F(Probe, AnExpressionNotInScopeIsInvalidAtTheUsersLine) {
  // nDotL is declared on line 19; just after line 16 it does not exist yet.
  Outcome o;
  (void)probeJson({bundledFrag, "--expr", "nDotL", "--at", "16"}, scratch, o);
  EXPECT_EQ(o.exit, 1);
  EXPECT_NE(o.out.find("4-phong-specular.frag:16:"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("'nDotL' : undeclared identifier"), std::string::npos) << o.out;
}

}  // namespace

namespace {

// `phongcheck stress`: the catalogue of extreme scenes.
class Stress : public ::testing::Test {
 protected:
  fs::path scratch = fs::temp_directory_path() / ("phongcheck-stress-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(scratch); }
  void TearDown() override { fs::remove_all(scratch); }
  nlohmann::json stress(std::vector<std::string> args, Outcome& o) {
    args.insert(args.begin(), "stress");
    args.insert(args.end(), {"--json", (scratch / "stress.json").string()});
    o = runInFolder(PHONGCHECK_TESTS_DIR "/e2e/stress", args, scratch, nullptr);
    return fs::exists(scratch / "stress.json") ? nlohmann::json::parse(slurp(scratch / "stress.json")) : nlohmann::json();
  }
};

const nlohmann::json* sceneOf(const nlohmann::json& j, const std::string& step, const std::string& scene) {
  for (const auto& s : j["steps"])
    if (s["id"] == step)
      for (const auto& c : s["scenes"])
        if (c["name"] == scene) return &c;
  return nullptr;
}

TEST_F(Stress, BundledShadersDoWhatTheCatalogueExpects) {
  Outcome o;
  const auto j = stress({}, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("OUTCOME  EXPECTED   MAX ERR       TOLERANCE    NAN PX  UNDEF PX"), std::string::npos) << o.out;
  ASSERT_GE(j["stress"]["scenes"].size(), 20u);
  for (const auto& s : j["stress"]["scenes"]) {
    EXPECT_TRUE(s["as_expected"].get<bool>()) << s.dump();
    EXPECT_FALSE(s["purpose"].get<std::string>().empty()) << s.dump();
  }
  // The double reference agrees with long double to ~1e-12 over every defined point.
  EXPECT_LT(j["stress"]["reference_long_double"]["largest_relative_error"].get<double>(), 1e-11);
  EXPECT_GT(j["stress"]["reference_long_double"]["points"].get<long>(), 100000);
  // Where the highlight is stiff the tolerance grows well past the canvas's;
  // where nothing is stiff it stays the canvas tolerance.
  const auto* stiff = sceneOf(j, "4-blinn-phong", "stiff-se-10000");
  ASSERT_NE(stiff, nullptr);
  EXPECT_GT(stiff->at("tolerance_range")[1].get<double>(), 4.0 / 255.0);
  const auto* broad = sceneOf(j, "4-phong-specular", "se-1");
  ASSERT_NE(broad, nullptr);
  EXPECT_LT(broad->at("tolerance_range")[1].get<double>(), 1.1 / 255.0);
  // Undefined answers are named and not compared.
  const auto* seZero = sceneOf(j, "4-phong-specular", "se-zero");
  ASSERT_NE(seZero, nullptr);
  EXPECT_EQ(seZero->at("undefined")[0]["cause"], "pow-zero-to-zero");
  const auto* opposite = sceneOf(j, "4-blinn-phong", "light-opposite-eye");
  ASSERT_NE(opposite, nullptr);
  EXPECT_EQ(opposite->at("undefined")[0]["cause"], "half-vector-zero");
  EXPECT_EQ(opposite->at("undefined")[0]["pixels"], 1);
  // The bundled Blinn-Phong shader normalises L + V unguarded: its NaN is
  // hidden by max(·, 0), and found at its line, at the singular pixel.
  EXPECT_NE(opposite->value("nan_source", "").find("4-blinn-phong.frag:21 by normalize(lightDirection + eyeDirection)"), std::string::npos)
      << opposite->dump();
  EXPECT_NE(opposite->value("nan_source", "").find("first (95, 95)"), std::string::npos) << opposite->dump();
  EXPECT_EQ(opposite->at("nan_pixels"), 0);         // hidden in the output...
  EXPECT_EQ(opposite->at("nan_source_pixels"), 1);  // ...made at one pixel
  EXPECT_EQ(opposite->value("diagnosis", "").rfind("unstable: NaN or Inf first made at", 0), 0u) << opposite->dump();
  // The bundled shaders declare highp: no drift under fp16.
  for (const auto& p : j["stress"]["precision"]) EXPECT_EQ(p["drifting_pixels"], 0) << p.dump();
}

TEST_F(Stress, StiffScenesPassAtFloatPrecisionOnlyThroughConditioning) {
  Outcome o;
  const auto j = stress({"--strict"}, o);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  const auto* stiff = sceneOf(j, "4-blinn-phong", "stiff-se-10000");
  ASSERT_NE(stiff, nullptr);
  // A single strict tolerance would fail this correct shader at its peak.
  EXPECT_GT(stiff->at("max_error").get<double>(), stiff->at("tolerance").get<double>());
  EXPECT_EQ(stiff->at("status"), "pass");
}

TEST_F(Stress, UnstableAndWrongShadersAreNamedWithTheirCause) {
  Outcome o;
  const auto j = stress({"unstable"}, o);
  ASSERT_EQ(o.exit, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("left out (the submission maps no shaders to them):"), std::string::npos) << o.out;
  // The halved exponent hides in the canvas tolerance nowhere: the stiff highlight shows it.
  const auto* stiff = sceneOf(j, "4-blinn-phong", "stiff-se-10000");
  ASSERT_NE(stiff, nullptr);
  EXPECT_EQ(stiff->at("status"), "fail");
  // L = toLight / distance with the light on the surface: a division by zero, at the singular pixel.
  const auto* onSurface = sceneOf(j, "5-att-inverse-square", "light-on-surface");
  ASSERT_NE(onSurface, nullptr);
  EXPECT_NE(onSurface->value("nan_source", "").find("divide-by-distance.frag:21 by … / distance: it divides by zero at 1 pixels, first (95, 95)"),
            std::string::npos) << onSurface->dump();
  EXPECT_EQ(onSurface->at("nan_pixels"), 1);
  // mediump really is fp16 on the precision check's renderer: the highlight
  // drifts. llvmpipe uses fp16 only on CPUs with F16C; elsewhere nothing can drift.
  const bool f16c = slurp("/proc/cpuinfo").find(" f16c") != std::string::npos;
  bool sawMediump = false;
  for (const auto& p : j["stress"]["precision"]) {
    if (p["step"] != "4-phong-specular") continue;
    sawMediump = true;
    if (!f16c) continue;
    EXPECT_GT(p["drifting_pixels"].get<int>(), 0) << p.dump();
    EXPECT_GT(p["max_drift"].get<double>(), 0.01) << p.dump();
  }
  EXPECT_TRUE(sawMediump);
  if (f16c) {
    EXPECT_NE(o.out.find("warning: "), std::string::npos) << o.out;
  }
}

}  // namespace

namespace {

// `phongcheck study --quick`: the table and the plot, and what they must show.
TEST(Study, QuickSweepWritesTableJsonAndPlotAndPhongErrorFallsWithTessellation) {
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-study-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const Outcome o = runInFolder(scratch, {"study", "--quick", "--out", (scratch / "s").string()}, scratch, nullptr);
  ASSERT_EQ(o.exit, 0) << o.out << o.err;
  for (const char* f : {"study.csv", "study.json", "study.svg"}) EXPECT_TRUE(fs::exists(scratch / "s" / f)) << f;

  std::istringstream csv(slurp(scratch / "s" / "study.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "model,slices,stacks,triangles,image_px,compile_ms,first_draw_ms,draw_ms_median,rmse,max_error,pixels");
  std::map<std::string, std::vector<std::pair<int, double>>> rmseBySlices;
  while (std::getline(csv, line)) {
    std::vector<std::string> cell;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 11u) << line;
    EXPECT_GT(std::stod(cell[7]), 0.0) << line;  // a warm draw takes time
    EXPECT_GT(std::stoi(cell[10]), 1000) << line;  // pixels compared
    rmseBySlices[cell[0]].emplace_back(std::stoi(cell[1]), std::stod(cell[8]));
  }
  ASSERT_EQ(rmseBySlices.size(), 3u);
  for (const auto& [model, rows] : rmseBySlices) {
    ASSERT_EQ(rows.size(), 4u) << model;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].first, 2 * rows[i - 1].first) << model;
      EXPECT_LT(rows[i].second, rows[i - 1].second) << model << " at " << rows[i].first << " slices";
    }
  }
  // Per-pixel Phong converges faster than Gouraud: at the finest mesh its error is lower.
  EXPECT_LT(rmseBySlices["Phong"].back().second, rmseBySlices["Gouraud"].back().second);

  const auto json = nlohmann::json::parse(slurp(scratch / "s" / "study.json"));
  EXPECT_EQ(json["conditions"]["LP_NUM_THREADS"], "1");
  EXPECT_EQ(json["conditions"]["MESA_SHADER_CACHE_DISABLE"], "true");
  EXPECT_EQ(json["points"].size(), 12u);
  const std::string svg = slurp(scratch / "s" / "study.svg");
  EXPECT_NE(svg.find("median warm draw time (ms)"), std::string::npos);
  EXPECT_NE(svg.find("RMSE against the exact sphere"), std::string::npos);
  std::size_t polylines = 0;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 3u);  // one curve per model
  fs::remove_all(scratch);
}


// `phongcheck serve`: a command sent to it runs in a child of the server
// (the renderer already loaded) and behaves as the command run directly.
// Each test has a server of its own: its socket lives in the test's own
// XDG_RUNTIME_DIR, where no other test's command looks.
class Serve : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("phongcheck-serve-" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_ / "run");
    fs::permissions(scratch_ / "run", fs::perms::owner_all);
    server_ = startServer("30");
  }
  void TearDown() override {
    if (server_ > 0) {
      kill(server_, SIGTERM);
      waitpid(server_, nullptr, 0);
    }
    fs::remove_all(scratch_);
  }
  // A server for this test's runtime folder, once it says it serves; its stderr in server.log.
  pid_t startServer(const char* idleSeconds) {
    const fs::path log = scratch_ / "server.log";
    const pid_t pid = fork();
    if (pid == 0) {
      setenv("XDG_RUNTIME_DIR", (scratch_ / "run").c_str(), 1);
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      dup2(fd, 2);
      execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "serve", "--idle", idleSeconds, static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < (phongcheck::kAddressSanitizer ? 600 : 100) && slurp(log).find("serving at") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_NE(slurp(log).find("serving at"), std::string::npos) << slurp(log);
    return pid;
  }
  // The command run in `folder`, through the server or (served = false) not.
  Outcome command(const std::vector<std::string>& args, bool served, const fs::path& folder = PHONGCHECK_TESTS_DIR,
                  toml::table env = {}) {
    env.insert_or_assign("XDG_RUNTIME_DIR", (scratch_ / "run").string());
    if (!served) env.insert_or_assign("PHONGCHECK_NO_SERVER", "1");
    return runInFolder(folder, args, scratch_, &env);
  }
  // A report without what varies from run to run: its timings.
  static nlohmann::json withoutTimings(nlohmann::json j) {
    if (j.is_object()) {
      j.erase("timings_ms");
      for (auto& [k, v] : j.items()) v = withoutTimings(v);
    } else if (j.is_array()) {
      for (auto& v : j) v = withoutTimings(v);
    }
    return j;
  }
  // The pid the server last logged for a command it serves.
  pid_t lastServedPid() {
    const std::string log = slurp(scratch_ / "server.log");
    const std::size_t at = log.rfind("(pid ");
    return at == std::string::npos ? -1 : pid_t(std::stol(log.substr(at + 5)));
  }
  // Whether any live process is in this group (a served command and its workers; zombies are dead).
  static bool groupAlive(pid_t group) {
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
      const std::string stat = slurp(entry.path() / "stat");
      const std::size_t close = stat.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream fields(stat.substr(close + 2));
      char state = 0;
      long parent = 0, pgrp = 0;
      fields >> state >> parent >> pgrp;
      if (pgrp == group && state != 'Z' && state != 'X') return true;
    }
    return false;
  }
  int servedCount() {
    const std::string log = slurp(scratch_ / "server.log");
    int n = 0;
    for (std::size_t at = 0; (at = log.find("serving `", at)) != std::string::npos; ++at) ++n;
    return n;
  }

  fs::path scratch_;
  pid_t server_ = -1;
};

TEST_F(Serve, ACommandItServesIsTheCommandRunDirectly) {
  const std::string json = (scratch_ / "r.json").string();
  for (const char* frag : {"../shaders/4-phong-specular.frag", "diagnose/cases/kd-in-specular/shader.frag"}) {
    const std::vector<std::string> args = {"check", "--step", "4-phong-specular", "diagnose/cases/kd-in-specular/shader.vert", frag,
                                           "--json", json};
    const Outcome direct = command(args, false);
    const auto directReport = withoutTimings(nlohmann::json::parse(slurp(json)));
    const int before = servedCount();
    const Outcome served = command(args, true);
    EXPECT_EQ(servedCount(), before + 1) << "the command did not go through the server";
    EXPECT_EQ(served.exit, direct.exit) << served.out << served.err;
    EXPECT_EQ(withoutTimings(nlohmann::json::parse(slurp(json))), directReport) << frag;
    EXPECT_EQ(served.out.substr(served.out.rfind('\n', served.out.size() - 2)), direct.out.substr(direct.out.rfind('\n', direct.out.size() - 2)));
  }
  // The caller's environment reaches the command, not the server's.
  const Outcome annotated = command({"check", "--step", "4-phong-specular", "diagnose/cases/kd-in-specular/shader.vert",
                                     "diagnose/cases/kd-in-specular/shader.frag"},
                                    true, PHONGCHECK_TESTS_DIR, toml::table{{"GITHUB_ACTIONS", "true"}, {"GITHUB_STEP_SUMMARY", ""}});
  EXPECT_NE(annotated.out.find("::error"), std::string::npos) << annotated.out;
}

TEST_F(Serve, CtrlCStopsTheCommandAndItsWorkersButNotTheServer) {
  const fs::path submission = kCases / "run-endless-loop-times-out-and-run-goes-on" / "submission";
  const fs::path forever = submission / "forever.frag";
  for (int sig : {SIGINT, SIGKILL}) {
    const pid_t client = fork();
    if (client == 0) {
      setenv("XDG_RUNTIME_DIR", (scratch_ / "run").c_str(), 1);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1), dup2(null, 2);
      execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "check", "--step", "1-normals", (submission / "1-normals.vert").c_str(), forever.c_str(),
            "--timeout", "60", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(phongcheck::kAddressSanitizer ? 4000 : 1500));
    const pid_t served = lastServedPid();  // the command's group: it and its workers
    ASSERT_GT(served, 0) << slurp(scratch_ / "server.log");
    EXPECT_TRUE(groupAlive(served)) << "the command should be spinning";
    kill(client, sig);
    int status = 0;
    waitpid(client, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    std::this_thread::sleep_for(std::chrono::milliseconds(phongcheck::kAddressSanitizer ? 2000 : 500));
    EXPECT_FALSE(groupAlive(served)) << "the command or a worker outlived its caller (signal " << sig << ")";
  }
  const Outcome after = command({"check", "--step", "1-normals", (submission / "1-normals.vert").string(),
                                 (submission / "1-normals.frag").string()},
                                true);
  EXPECT_EQ(after.exit, 0) << after.out << after.err;
  EXPECT_EQ(servedCount(), 3);
}

TEST_F(Serve, OneServerPerBuildAndAnIdleOneStopsAndRemovesItsSocket) {
  const Outcome second = command({"serve"}, true);
  EXPECT_EQ(second.exit, 0);
  EXPECT_NE(second.err.find("already runs"), std::string::npos) << second.err;
  kill(server_, SIGTERM);
  waitpid(server_, nullptr, 0);
  EXPECT_TRUE(fs::is_empty(scratch_ / "run" / "phongcheck")) << "the socket was left behind";
  server_ = startServer("0.3");
  int status = -1;
  for (int i = 0; i < 300 && waitpid(server_, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "an idle server should stop by itself";
  server_ = -1;
  EXPECT_TRUE(fs::is_empty(scratch_ / "run" / "phongcheck"));
  // With no server, the command runs here as always.
  EXPECT_EQ(command({"--version"}, true).exit, 0);
}

}  // namespace
