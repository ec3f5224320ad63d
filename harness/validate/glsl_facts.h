// What a shader's text is made of, read from glslang's AST rather than with
// patterns: every function (helpers too), every variable with its type and
// storage, every assignment, the operations whose result GLSL ES leaves
// undefined for some operands, every matrix × vector product, and where
// main() ends and returns. Positions are in the prepared text (what the
// compiler got: PreparedSource::text); map lines back with
// PreparedSource::map. Plain data: nothing here includes glslang.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace phongcheck {

inline constexpr std::size_t kNoOffset = std::size_t(-1);

struct TextSpan {
  std::size_t begin = kNoOffset;  // offsets into the prepared text; kNoOffset: not found in it (a macro expanded there)
  std::size_t end = kNoOffset;
  [[nodiscard]] bool found() const { return begin != kNoOffset && end != kNoOffset && begin <= end; }
};

struct GlslFunction {
  std::string name;        // "main", "phong"
  std::string returnType;  // "void", "vec3"
  int line = 0;            // compiler line of its definition
  TextSpan definition;     // from its return type to its closing brace
  TextSpan body;           // from '{' to '}', both included
};

enum class VariableStorage { Global, Local, Parameter, Uniform, Attribute, Varying, Output, BuiltIn };

struct GlslVariable {
  std::string name;
  std::string type;       // "vec3", "mat4", "float[2]", "LampT"
  std::string precision;  // "highp", "mediump", "lowp" or ""
  VariableStorage storage = VariableStorage::Local;
  std::string function;   // where a local or parameter lives; "" at global scope
  int line = 0;           // compiler line where it first appears (its declaration when it has an initialiser)
};

struct GlslAssignment {
  std::string target;    // the variable written ("v_Normal" for v_Normal.xyz = …)
  std::string op;        // "=", "+=", "*=", …
  std::string function;
  int line = 0;
  std::string copiedUniform;  // `v_State = u_State;`: the scalar uniform the value is, whole; else ""
};

// The operations whose result GLSL ES 1.00 (§8) leaves undefined for some
// operands: normalize of a zero vector, pow of a negative base (or of 0 to
// a power ≤ 0), sqrt of a negative, inversesqrt and log of a non-positive,
// a division by zero.
enum class UndefinedOpKind { Normalize, Pow, Sqrt, InverseSqrt, Log, Log2, Division };
[[nodiscard]] const char* undefinedOpName(UndefinedOpKind kind);

struct GlslOperation {
  UndefinedOpKind kind = UndefinedOpKind::Pow;
  std::string function;          // where it is
  int line = 0;                  // compiler line
  std::string resultType;        // "float", "vec3"
  std::vector<std::string> operandTypes;  // a call's argument types; a division's divisor type
  std::string precision;         // of the result ("mediump"), or "" where none applies
  // A call: its name and its whole text; a division: the '/' (or '/=') and
  // the divisor. Not found when a macro makes it.
  TextSpan name;
  TextSpan operands;             // a call: inside its parentheses; a division: the divisor
  bool compoundAssignment = false;  // x /= y
  // The built-in its result flows straight into through arithmetic, if one
  // of those that drop NaN on llvmpipe: "max", "min", "clamp", "mix", "step", "smoothstep".
  std::string hiddenBy;
  // Its result reaches nothing the shader outputs (glslang_dead_values.h):
  // undefined or not, it changes no pixel, so it is not watched.
  bool dead = false;
};

struct GlslMatrixProduct {
  std::string matrix;  // the matrix variable ("u_MvpMatrix")
  std::string vector;  // the vector variable, when the operand is one ("a_Position")
  VariableStorage vectorStorage = VariableStorage::Local;
  std::string function;
  int line = 0;
};

// A scalar uniform compared with a constant: `u_Mode == 2`, `u_isBlinn < 0.5`
// (written either way round; kept with the uniform on the left). What
// values a mode switch takes is written only here.
struct GlslComparison {
  std::string uniform;  // or, with ofVarying, the varying compared (a copy the vertex shader makes of a uniform)
  std::string op;  // "==", "!=", "<", ">", "<=", ">="
  double value = 0.0;
  std::string function;
  int line = 0;
  bool ofVarying = false;
};

// A local declared again in an inner block and never read there
// (`float shine = pow(…);` inside an `if` below an outer `float shine`):
// what the inner one is given is lost, and the outer one, read after the
// block, keeps its old value. Compiler lines.
struct GlslHiddenLocal {
  std::string name;
  std::string function;
  int line = 0, column = 0;  // the inner declaration
  int outerLine = 0;         // where the outer one first appears (its declaration)
  int readLine = 0;          // where the outer one is last read, after the inner declaration
};

// A local variable read where nothing can have been written to it yet
// (`vec3 diffuse;` then `diffuse += …` in the lamp loop): GLSL ES leaves its
// value undefined, and the compiler may make anything of what it meets.
// Said only where the read surely runs before any write: its first
// appearance in its function is that read, and no `if`, `?:`, `&&`, `||`,
// loop that may not run, or earlier break / continue / return / discard
// stands between the function's start and it. Compiler lines.
struct GlslUnsetRead {
  std::string name;
  std::string function;
  std::string type;  // "vec3", "float", a struct's name; "" where no example value is written
  int line = 0, column = 0;
};

struct GlslFacts {
  std::vector<GlslFunction> functions;  // in source order
  std::vector<GlslVariable> variables;  // one per variable, in order of first appearance
  std::vector<GlslAssignment> assignments;
  std::vector<GlslOperation> operations;  // in source order
  std::vector<GlslMatrixProduct> matrixProducts;
  std::vector<GlslComparison> comparisons;
  std::vector<GlslHiddenLocal> hiddenLocals;
  std::vector<GlslUnsetRead> unsetReads;
  // Locals whose first appearance (the declaration, where it has a value)
  // may not run at a given pixel or vertex: inside an `if`, `?:`, `&&`,
  // `||`, a loop that may not run, or after a break / continue / return /
  // discard. (name, compiler line). A probe there must prove it is reached.
  std::vector<std::pair<std::string, int>> conditionalLocals;
  // Each value given to a local that nothing live reads (it reaches no
  // output, condition, return or call): (name, compiler line).
  std::vector<std::pair<std::string, int>> deadLocals;
  std::vector<std::string> builtInsCalled;  // of dot, reflect, length, distance, pow: each called, once, in order
  std::vector<std::size_t> mainReturns;  // offsets of each `return` keyword in main()
  std::string colourOutput;              // gl_FragColor, gl_FragData or the `out vec4` written; "" in a vertex shader
  [[nodiscard]] const GlslFunction* function(const std::string& name) const;
  [[nodiscard]] std::vector<const GlslVariable*> uniforms() const;
};

}  // namespace phongcheck
