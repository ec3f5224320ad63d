// The seam between the harness and a GL implementation. One implementation
// per backend (OSMesa now; surfaceless EGL can follow), chosen in
// renderer_factory.cpp. Lifecycle:
//   1. makeRenderer() creates the context (in the process that will draw;
//      llvmpipe starts threads, so never fork after this).
//   2. compile() builds a program from prepared sources and makes it current.
//   3. draw() renders the current program into an RGBA32F target with the
//      harness's fixed GL state and reads it back unclamped, in image order.
#pragma once

#include "harness/core/float_image.h"
#include "harness/core/program_inputs.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phongcheck {

struct CompileResult {
  bool ok = false;
  std::string vertexLog;
  std::string fragmentLog;
  std::string linkLog;
  double compileMs = 0.0;  // compile + link
  std::vector<std::string> activeAttributes;  // what Mesa's link kept (a dead `0.0 * a_Color` is not among them)
};

struct DrawRequest {
  int width = 0;
  int height = 0;
  std::array<float, 3> background{0.0f, 0.2f, 0.1f};
  const ProgramInputs* inputs = nullptr;
  const std::vector<std::uint32_t>* indices = nullptr;
};

struct DrawResult {
  FloatImage image;
  std::vector<std::string> uploadProblems;  // GL errors after an upload, inputs GL did not find
  double drawMs = 0.0;                      // draw + finish; the first includes the JIT
  double readbackMs = 0.0;
  bool firstDrawOfProgram = false;
  std::string error;  // the renderer itself failed
};

struct RendererOptions {
  // llvmpipe computes mediump in fp16 when the CPU has F16C; the override to
  // SSE4.1 makes every precision fp32, as the reference assumes.
  bool forceFp32 = true;
  // LLVM optimisation passes off: the first draw's JIT drops from ~55 to
  // ~31 ms with a bit-identical image (DESIGN.md). A user's GALLIVM_PERF wins.
  bool fastJit = true;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  [[nodiscard]] virtual std::string describe() const = 0;
  [[nodiscard]] virtual CompileResult compile(const std::string& vertexText, const std::string& fragmentText) = 0;
  [[nodiscard]] virtual DrawResult draw(const DrawRequest& request) = 0;
};

struct RendererOrError {
  std::unique_ptr<Renderer> renderer;
  std::string error;
};

[[nodiscard]] RendererOrError makeRenderer(const RendererOptions& options);

// Loads what makeRenderer() needs without making a context (`serve` does
// it once, before it forks a child per command); empty, or why it cannot.
[[nodiscard]] std::string preloadRenderer();

}  // namespace phongcheck
