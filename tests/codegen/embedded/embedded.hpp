#pragma once
// What the embedded tests (test_arm_qemu.cpp, test_fpid.cpp) share beyond ../codegen_harness.hpp.
#include <string>

#include "../codegen_harness.hpp"

namespace codegen_test {

/// The generator's options for `name` in `scalar` (no source file named in the header).
inline fuzzy::CodegenOptions options(const std::string& name, fuzzy::CScalar scalar) {
  fuzzy::CodegenOptions o;
  o.name = name;
  o.scalar = scalar;
  return o;
}

}  // namespace codegen_test
