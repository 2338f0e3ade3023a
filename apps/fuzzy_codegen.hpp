#pragma once
/// \file fuzzy_codegen.hpp
/// `fuzzy codegen ENGINE --out DIR [--name NAME] [--scalar double|float|q15|q31]` (docs/cli.md,
/// docs/codegen.md): the engine as C99, DIR/NAME.h and DIR/NAME.c.
#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy_cli {

/// NAME's default: the engine file's stem as a C identifier ("kp" for rules/paper/kp.ini; other
/// characters become _, a leading digit gets a _ before it).
std::string codegen_default_name(const std::string& engine_path);

/// Generates `engine` (read from `engine_path`) and writes the two files into `out_dir` (created if
/// needed); prints what it wrote. `name` empty: codegen_default_name. Returns the exit status.
/// @throws fuzzy::Error when the engine cannot be generated or a file cannot be written.
int run_codegen(const fuzzy::Engine& engine, const std::string& engine_path, const std::string& out_dir,
                std::string name, const std::string& scalar);

}  // namespace fuzzy_cli
