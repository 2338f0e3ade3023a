/// \file fuzzy_codegen.cpp
/// `fuzzy codegen` (fuzzy_codegen.hpp): options to fuzzy::generate_c, the files written.
#include "fuzzy_codegen.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "fuzzy/codegen.hpp"
#include "fuzzy/io/file.hpp"

namespace fuzzy_cli {

std::string codegen_default_name(const std::string& engine_path) {
  std::string name = std::filesystem::path(engine_path).stem().string();
  for (char& c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 || static_cast<unsigned char>(c) >= 0x80) c = '_';
  }
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) != 0) name.insert(0, "_");
  return name;
}

int run_codegen(const fuzzy::Engine& engine, const std::string& engine_path, const std::string& out_dir,
                std::string name, const std::string& scalar) {
  fuzzy::CodegenOptions o;
  o.name = name.empty() ? codegen_default_name(engine_path) : std::move(name);
  o.scalar = scalar == "float" ? fuzzy::CScalar::float_
             : scalar == "q15" ? fuzzy::CScalar::q15
             : scalar == "q31" ? fuzzy::CScalar::q31
                               : fuzzy::CScalar::double_;
  o.source = std::filesystem::path(engine_path).filename().string();
  {
    std::ifstream f(engine_path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    o.source_sha256 = fuzzy::sha256_hex(bytes);
  }
  const fuzzy::GeneratedC g = fuzzy::generate_c(engine, o);
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  const std::filesystem::path h = dir / (o.name + ".h"), c = dir / (o.name + ".c");
  fuzzy::write_text_file(h, g.header);
  fuzzy::write_text_file(c, g.source);
  std::cout << "wrote " << h.string() << " and " << c.string() << "\n";
  return 0;
}

}  // namespace fuzzy_cli
