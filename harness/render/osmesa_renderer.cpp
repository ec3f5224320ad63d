// OSMesa + llvmpipe. The default framebuffer is a 1×1 dummy; every draw goes
// to an RGBA32F + DEPTH32F framebuffer object so NaN, Inf, negatives and
// values above 1 survive to the read-back.
#define GL_GLEXT_PROTOTYPES 1
#include "harness/render/osmesa_renderer.h"

#include "harness/render/llvmpipe_text.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <utility>

namespace phongcheck {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Shader and program info logs are read the same way with different getters.
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 0)), '\0');
  if (length > 0) getLog(object, length, nullptr, log.data());
  while (!log.empty() && log.back() == '\0') log.pop_back();
  return log;
}

std::string shaderLog(GLuint shader) { return infoLog(shader, glGetShaderiv, glGetShaderInfoLog); }
std::string programLog(GLuint program) { return infoLog(program, glGetProgramiv, glGetProgramInfoLog); }

std::string glErrorText(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error " + std::to_string(e);
  }
}

void drainGlErrors() {
  while (glGetError() != GL_NO_ERROR) {
  }
}

// Upload one value by its declared type; false if GL rejected it.
bool upload(GLint location, const UniformValue& u) {
  const GLfloat* f = u.floats.data();
  const GLint* i = u.ints.data();
  switch (u.type) {
    case GlslType::Float: glUniform1fv(location, 1, f); break;
    case GlslType::Vec2: glUniform2fv(location, 1, f); break;
    case GlslType::Vec3: glUniform3fv(location, 1, f); break;
    case GlslType::Vec4: glUniform4fv(location, 1, f); break;
    case GlslType::Mat2: glUniformMatrix2fv(location, 1, GL_FALSE, f); break;
    case GlslType::Mat3: glUniformMatrix3fv(location, 1, GL_FALSE, f); break;
    case GlslType::Mat4: glUniformMatrix4fv(location, 1, GL_FALSE, f); break;
    case GlslType::Int: case GlslType::Bool: case GlslType::Sampler2D: case GlslType::SamplerCube:
      glUniform1iv(location, 1, i); break;
    case GlslType::IVec2: case GlslType::BVec2: glUniform2iv(location, 1, i); break;
    case GlslType::IVec3: case GlslType::BVec3: glUniform3iv(location, 1, i); break;
    case GlslType::IVec4: case GlslType::BVec4: glUniform4iv(location, 1, i); break;
    case GlslType::Other: return false;
  }
  return true;
}

class OsmesaRenderer final : public Renderer {
 public:
  explicit OsmesaRenderer(OSMesaContext context) : context_(context) {}

  // Empty on success, else why the context cannot be used.
  std::string makeCurrent(const RendererOptions& options) {
    if (!OSMesaMakeCurrent(context_, dummyPixel_, GL_UNSIGNED_BYTE, 1, 1)) return "OSMesa could not make its context current";
    description_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", GL " +
                   reinterpret_cast<const char*>(glGetString(GL_VERSION)) +
                   (options.forceFp32 ? ", fp32 (CPU caps sse4.1)" : ", mediump as the driver does it");
    return {};
  }

  ~OsmesaRenderer() override {
    ownContext();  // the GL objects below are this context's
    releaseProgram();
    for (auto& [size, target] : targets_) {
      glDeleteFramebuffers(1, &target.framebuffer);
      glDeleteRenderbuffers(2, target.renderbuffers);
    }
    if (vertexArray_ != 0) glDeleteVertexArrays(1, &vertexArray_);
    OSMesaDestroyContext(context_);
  }

  std::string describe() const override { return description_; }

  CompileResult compile(const std::string& vertexText, const std::string& fragmentText) override {
    ownContext();
    // The same texts again (init tries a program at many steps, a probe
    // restores the drawn one): the linked program is reused, its uniforms
    // set back to 0 as a new link leaves them, and no JIT is paid twice.
    for (auto it = linked_.begin(); it != linked_.end(); ++it) {
      if (it->vertex != vertexText || it->fragment != fragmentText) continue;
      Linked hit = std::move(*it);
      linked_.erase(it);
      program_ = hit.program;
      zeroUniforms(program_);
      drawnWithProgram_ = true;
      CompileResult again = hit.result;
      again.compileMs = 0.0;
      linked_.push_back(std::move(hit));
      return again;
    }
    program_ = 0;
    CompileResult result;
    const auto start = std::chrono::steady_clock::now();
    const GLuint vertex = compileStage(GL_VERTEX_SHADER, vertexText, result.vertexLog);
    const GLuint fragment = compileStage(GL_FRAGMENT_SHADER, withHighpInts(fragmentText), result.fragmentLog);
    GLint vertexOk = GL_FALSE, fragmentOk = GL_FALSE, linked = GL_FALSE;
    glGetShaderiv(vertex, GL_COMPILE_STATUS, &vertexOk);
    glGetShaderiv(fragment, GL_COMPILE_STATUS, &fragmentOk);
    if (vertexOk && fragmentOk) {
      program_ = glCreateProgram();
      glAttachShader(program_, vertex);
      glAttachShader(program_, fragment);
      glLinkProgram(program_);
      glGetProgramiv(program_, GL_LINK_STATUS, &linked);
      result.linkLog = programLog(program_);
      if (linked) result.activeAttributes = activeAttributes(program_);
    }
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    result.compileMs = millisecondsSince(start);
    result.ok = vertexOk && fragmentOk && linked;
    if (!result.ok) {
      if (program_ != 0) glDeleteProgram(program_);
      program_ = 0;
    } else {
      if (linked_.size() == kLinkedKept) {
        glDeleteProgram(linked_.front().program);
        linked_.erase(linked_.begin());
      }
      linked_.push_back({vertexText, fragmentText, program_, result});
    }
    drawnWithProgram_ = false;
    return result;
  }

  DrawResult draw(const DrawRequest& request) override {
    ownContext();
    DrawResult result;
    if (program_ == 0) {
      result.error = "draw without a compiled program";
      return result;
    }
    drainGlErrors();
    bindTarget(request.width, request.height);
    glUseProgram(program_);
    setFixedState(request);
    const std::vector<GLuint> buffers = bindInputs(request, result.uploadProblems);

    const auto start = std::chrono::steady_clock::now();
    glDrawElements(GL_TRIANGLES, GLsizei(request.indices->size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
    result.drawMs = millisecondsSince(start);
    result.firstDrawOfProgram = !drawnWithProgram_;
    drawnWithProgram_ = true;
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) result.error = "draw failed: " + glErrorText(e);

    const auto readStart = std::chrono::steady_clock::now();
    result.image = readBack(request.width, request.height);
    result.readbackMs = millisecondsSince(readStart);

    for (int a = 0; a < 16; ++a) glDisableVertexAttribArray(GLuint(a));
    glDeleteBuffers(GLsizei(buffers.size()), buffers.data());
    return result;
  }

 private:
  // GL has one current context per thread. Where two renderers live in one
  // process (init's beside a check's, in a bench or a test), each call makes
  // this one current again, else it would draw in the other's, or in none
  // once that one is destroyed.
  void ownContext() {
    if (OSMesaGetCurrentContext() != context_) (void)OSMesaMakeCurrent(context_, dummyPixel_, GL_UNSIGNED_BYTE, 1, 1);
  }

  struct Target {
    GLuint framebuffer = 0;
    GLuint renderbuffers[2] = {0, 0};
  };

  static GLuint compileStage(GLenum stage, const std::string& text, std::string& log) {
    const GLuint shader = glCreateShader(stage);
    const GLchar* source = text.c_str();
    const GLint length = GLint(text.size());
    glShaderSource(shader, 1, &source, &length);
    glCompileShader(shader);
    log = shaderLog(shader);
    return shader;
  }

  void releaseProgram() {
    for (const auto& l : linked_) glDeleteProgram(l.program);
    linked_.clear();
    program_ = 0;
  }

  static std::vector<std::string> activeAttributes(GLuint program) {
    std::vector<std::string> names;
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_ATTRIBUTES, &count);
    for (GLint i = 0; i < count; ++i) {
      char name[256];
      GLint size = 0;
      GLenum type = 0;
      glGetActiveAttrib(program, GLuint(i), sizeof name, nullptr, &size, &type, name);
      names.emplace_back(name);
    }
    return names;
  }

  // Every active uniform back to 0, as glLinkProgram leaves it.
  static void zeroUniforms(GLuint program) {
    glUseProgram(program);
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    const std::vector<float> zeros(16 * 64, 0.0f);
    const std::vector<int> izeros(4 * 64, 0);
    for (GLint i = 0; i < count; ++i) {
      char name[256];
      GLint size = 0;
      GLenum type = 0;
      glGetActiveUniform(program, GLuint(i), sizeof name, nullptr, &size, &type, name);
      const GLint location = glGetUniformLocation(program, name);
      const GLsizei n = GLsizei(std::min(size, 64));
      if (location < 0) continue;
      switch (type) {
        case GL_FLOAT: glUniform1fv(location, n, zeros.data()); break;
        case GL_FLOAT_VEC2: glUniform2fv(location, n, zeros.data()); break;
        case GL_FLOAT_VEC3: glUniform3fv(location, n, zeros.data()); break;
        case GL_FLOAT_VEC4: glUniform4fv(location, n, zeros.data()); break;
        case GL_FLOAT_MAT2: glUniformMatrix2fv(location, n, GL_FALSE, zeros.data()); break;
        case GL_FLOAT_MAT3: glUniformMatrix3fv(location, n, GL_FALSE, zeros.data()); break;
        case GL_FLOAT_MAT4: glUniformMatrix4fv(location, n, GL_FALSE, zeros.data()); break;
        case GL_INT: case GL_BOOL: case GL_SAMPLER_2D: case GL_SAMPLER_CUBE: glUniform1iv(location, n, izeros.data()); break;
        case GL_INT_VEC2: case GL_BOOL_VEC2: glUniform2iv(location, n, izeros.data()); break;
        case GL_INT_VEC3: case GL_BOOL_VEC3: glUniform3iv(location, n, izeros.data()); break;
        case GL_INT_VEC4: case GL_BOOL_VEC4: glUniform4iv(location, n, izeros.data()); break;
        default: break;
      }
    }
    drainGlErrors();
  }

  void bindTarget(int width, int height) {
    auto [it, created] = targets_.try_emplace({width, height});
    Target& t = it->second;
    if (created) {
      glGenFramebuffers(1, &t.framebuffer);
      glGenRenderbuffers(2, t.renderbuffers);
      glBindRenderbuffer(GL_RENDERBUFFER, t.renderbuffers[0]);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
      glBindRenderbuffer(GL_RENDERBUFFER, t.renderbuffers[1]);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
      glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.renderbuffers[0]);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.renderbuffers[1]);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  }

  // DESIGN.md "The render": depth LESS cleared to 1, no culling (WebGL's
  // default), viewport = image, the suite's background.
  static void setFixedState(const DrawRequest& request) {
    glViewport(0, 0, request.width, request.height);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClearColor(request.background[0], request.background[1], request.background[2], 1.0f);
    glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  std::vector<GLuint> bindInputs(const DrawRequest& request, std::vector<std::string>& problems) {
    if (vertexArray_ == 0) glGenVertexArrays(1, &vertexArray_);
    glBindVertexArray(vertexArray_);
    std::vector<GLuint> buffers;
    for (const auto& stream : request.inputs->attributes) {
      const GLint location = glGetAttribLocation(program_, stream.name.c_str());
      if (location < 0) {
        problems.push_back("attribute " + stream.name + " is not active in Mesa's link (optimised away?)");
        continue;
      }
      GLuint buffer = 0;
      glGenBuffers(1, &buffer);
      buffers.push_back(buffer);
      glBindBuffer(GL_ARRAY_BUFFER, buffer);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(stream.data.size() * sizeof(float)), stream.data.data(), GL_STATIC_DRAW);
      glVertexAttribPointer(GLuint(location), stream.components, GL_FLOAT, GL_FALSE, 0, nullptr);
      glEnableVertexAttribArray(GLuint(location));
    }
    GLuint elements = 0;
    glGenBuffers(1, &elements);
    buffers.push_back(elements);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(request.indices->size() * sizeof(std::uint32_t)),
                 request.indices->data(), GL_STATIC_DRAW);

    for (const auto& u : request.inputs->uniforms) {
      const GLint location = glGetUniformLocation(program_, u.name.c_str());
      if (location < 0) {
        problems.push_back("uniform " + u.name + " is not active in Mesa's link (optimised away?)");
        continue;
      }
      drainGlErrors();
      const bool known = upload(location, u);
      // A mismatched call (glUniform1f on an int) fails silently otherwise.
      if (const GLenum e = glGetError(); !known || e != GL_NO_ERROR) {
        problems.push_back("upload of uniform " + u.name + " (" + std::string(glslTypeName(u.type)) + ") failed: " +
                           (known ? glErrorText(e) : "type not supported"));
      }
    }
    return buffers;
  }

  // The one place GL's bottom-up rows become image order.
  static FloatImage readBack(int width, int height) {
    FloatImage image;
    image.width = width;
    image.height = height;
    std::vector<float> rows(std::size_t(width) * height * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rows.data());
    image.rgba.resize(rows.size());
    const std::size_t rowFloats = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y) {
      std::copy_n(&rows[std::size_t(height - 1 - y) * rowFloats], rowFloats, &image.rgba[std::size_t(y) * rowFloats]);
    }
    return image;
  }

  OSMesaContext context_;
  std::string description_;
  std::map<std::pair<int, int>, Target> targets_;
  GLuint vertexArray_ = 0;
  struct Linked {
    std::string vertex, fragment;
    GLuint program = 0;
    CompileResult result;
  };
  static constexpr std::size_t kLinkedKept = 8;
  std::vector<Linked> linked_;  // least recently used first; program_ is one of them
  GLuint program_ = 0;
  bool drawnWithProgram_ = false;
  unsigned char dummyPixel_[4] = {0, 0, 0, 0};
};

}  // namespace

RendererOrError makeOsmesaRenderer(const RendererOptions& options) {
  // llvmpipe reads these when the first context is made.
  if (options.forceFp32) setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
  if (options.fastJit) setenv("GALLIVM_PERF", "nopt", 0);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) return {nullptr, "OSMesa could not create a GL 3.3 core context"};
  auto renderer = std::make_unique<OsmesaRenderer>(context);
  if (auto error = renderer->makeCurrent(options); !error.empty()) return {nullptr, error};
  return {std::move(renderer), {}};
}

}  // namespace phongcheck
