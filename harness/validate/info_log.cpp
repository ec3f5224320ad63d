#include "harness/validate/info_log.h"

#include <cctype>
#include <regex>
#include <sstream>

namespace phongcheck {
namespace {

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

Diagnostic located(const PreparedSource& source, int compilerLine, Severity severity, std::string message,
                   const std::string& origin) {
  const SourceLine where = source.map(compilerLine);
  return {where.file, where.line, 0, severity, std::move(message), origin};
}

// glslang pads its messages ("'=' :  cannot convert …  "); an empty token
// ("'' : syntax error") says nothing.
std::string tidy(std::string message) {
  if (message.rfind("'' : ", 0) == 0) message.erase(0, 5);
  std::string out;
  for (char c : message) {
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// A parser that expected ';' met the next line's first token: the fix is at
// the end of the previous non-blank line, so say so.
void addSemicolonHint(Diagnostic& d, const PreparedSource& source) {
  if (d.message.find("syntax error") == std::string::npos || d.message.find("SEMICOLON") == std::string::npos) return;
  for (int line = d.line - 1; line >= 1; --line) {
    const std::string text = source.userLine(line);
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    if (text.find(';') == std::string::npos && text.find('{') == std::string::npos && text.find('}') == std::string::npos) {
      d.message += " (is a ';' missing at the end of line " + std::to_string(line) + "?)";
    }
    return;
  }
}

}  // namespace

int declarationLine(const PreparedSource& source, const std::string& name) {
  const std::regex declaration("\\b(varying|uniform|attribute|in|out)\\b[^;]*\\b" + name + "\\b");
  for (std::size_t i = 0; source.userLines && i < source.userLines->size(); ++i) {
    if (std::regex_search((*source.userLines)[i], declaration)) return int(i) + 1;
  }
  return 0;
}

int columnOf(const std::string& line, const std::string& token) {
  if (!token.empty()) {
    for (std::size_t at = line.find(token); at != std::string::npos; at = line.find(token, at + 1)) {
      const bool startOk = at == 0 || !isWordChar(line[at - 1]) || !isWordChar(token.front());
      const std::size_t end = at + token.size();
      const bool endOk = end >= line.size() || !isWordChar(line[end]) || !isWordChar(token.back());
      if (startOk && endOk) return int(at) + 1;
    }
  }
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string::npos ? 1 : int(first) + 1;
}

std::vector<Diagnostic> parseGlslangLog(const std::string& log, const PreparedSource& source) {
  static const std::regex located_(R"(^(ERROR|WARNING): [^:]*:(\d+): (.*)$)");
  static const std::regex quoted(R"('([^']+)')");
  std::vector<Diagnostic> out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, located_)) {
      const Severity severity = m[1] == "ERROR" ? Severity::Error : Severity::Warning;
      const std::string message = m[3];
      Diagnostic d = located(source, std::stoi(m[2]), severity, tidy(message), "glslang");
      std::smatch q;
      const std::string token = std::regex_search(message, q, quoted) ? q[1].str() : std::string();
      d.column = columnOf(source.userLine(d.line), token);
      addSemicolonHint(d, source);
      out.push_back(std::move(d));
    } else if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") == std::string::npos &&
               line.find("compilation terminated") == std::string::npos) {
      // An error without a place (a link error): keep it, on the file.
      out.push_back({source.origin.empty() ? std::string() : source.origin.front().file, 0, 0, Severity::Error,
                     line.substr(7), "glslang"});
    }
  }
  return out;
}

std::vector<Diagnostic> parseMesaLog(const std::string& log, const PreparedSource& source) {
  static const std::regex located_(R"(^\d+:(\d+)\((\d+)\): (error|warning): (.*)$)");
  std::vector<Diagnostic> out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\n') line.pop_back();
    std::smatch m;
    if (std::regex_match(line, m, located_)) {
      Diagnostic d = located(source, std::stoi(m[1]), m[3] == "error" ? Severity::Error : Severity::Warning, tidy(m[4]), "mesa");
      d.column = std::stoi(m[2]) + source.map(std::stoi(m[1])).columnOffset;
      out.push_back(std::move(d));
    } else if (line.find("error:") != std::string::npos) {
      out.push_back({source.origin.empty() ? std::string() : source.origin.front().file, 0, 0, Severity::Error,
                     line.substr(line.find("error:") + 7), "mesa"});
    }
  }
  return out;
}

}  // namespace phongcheck
