// The user's file, line and column of an offset in a prepared text, for
// diagnostics found by scanning that text. Each call scans on from the
// last, or from the start again for an earlier offset.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <string>

namespace phongcheck {

struct SourcePlace {
  const PreparedSource& source;
  int line = 1;
  std::size_t lineStart = 0, scanned = 0;
  Diagnostic at(std::size_t offset, std::string message, Severity severity = Severity::Error) {
    if (offset < scanned) line = 1, lineStart = 0, scanned = 0;
    for (; scanned < offset && scanned < source.text.size(); ++scanned)
      if (source.text[scanned] == '\n') ++line, lineStart = scanned + 1;
    const SourceLine where = source.map(line);
    return {where.file, where.line, int(offset - lineStart) + 1 + where.columnOffset, severity, std::move(message), "phongcheck"};
  }
};

}  // namespace phongcheck
