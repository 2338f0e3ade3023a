#pragma once
/// C code generation (docs/codegen.md): any engine the exact mode evaluates, as dependency-free
/// C99 (a header and a source file) that computes what fuzzy::Engine computes, in double, float or
/// fixed point (q15, q31), for microcontrollers and drives.
#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// The arithmetic of the generated code.
enum class CScalar {
  double_,  ///< double: the engine's own arithmetic (agrees with fuzzy::Engine)
  float_,   ///< float, with a certified bound on |generated - exact| written into the header
  q15,      ///< int16_t fixed point (format and bound in the header)
  q31,      ///< int32_t fixed point (format and bound in the header)
};

struct CodegenOptions {
  std::string name;            ///< the C prefix of every identifier (a C identifier), e.g. "kp"
  CScalar scalar = CScalar::double_;
  std::string source;          ///< the engine file as named to the generator (for the header); may be empty
  std::string source_sha256;   ///< its SHA-256 in hex (for the header); may be empty
};

/// The two files: NAME.h and NAME.c.
struct GeneratedC {
  std::string header, source;
};

/// Generates C for `engine` from its compiled plan.
/// @throws fuzzy::Error when the engine cannot be generated (for example Function terms, a sampled
///         integration mode, or a scalar type the engine's plan does not admit); the message says why.
GeneratedC generate_c(const Engine& engine, const CodegenOptions& options);

/// SHA-256 of `bytes`, as 64 lower-case hex digits (FIPS 180-4).
std::string sha256_hex(std::string_view bytes);

}  // namespace fuzzy
