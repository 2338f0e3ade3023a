// Encoding detection on every format (docs/formats.md, "Encoding"), and the names as written of the
// .fll and .fcl files (docs/formats.md, "Names as written"). The files of tests/data/encodings are
// written in Windows code pages by tests/data/generate/encodings.py; the expected names are its
// `PAGES` lists, here in UTF-8.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"
#include "fuzzy/io/encoding.hpp"
#include "spec_names.hpp"

namespace {

const std::string data_dir = std::string(FUZZYTRACK_DATA_DIR) + "/";

std::string bytes_of(const std::string& file) {
  return fuzzy::read_text_file(data_dir + file, "test file");
}

using test::has_note;
using test::shown_names;

struct Page {
  std::string file, encoding;
  std::vector<std::string> names;
};

const std::vector<Page> pages = {
    {"names_cp1250", "windows-1250", {"Obsługa", "słaba", "dobra", "Napiwek", "mały", "duży"}},
    {"names_cp1252", "windows-1252", {"Qualité", "médiocre", "élevée", "Résultat", "faible", "énorme"}},
    {"names_cp1254", "windows-1254", {"Sıcaklık", "Düşük", "Yüksek", "Hız", "yavaş", "hızlı"}},
    {"names_cp1251", "windows-1251", {"Скорость", "низкая", "высокая", "Тяга", "малая", "большая"}},
};

}  // namespace

TEST_CASE("every format detects a Windows code page and decodes the names to UTF-8", "[encoding]") {
  int files = 0;
  for (const Page& p : pages) {
    for (const char* ext : {".fll", ".fcl", ".ini", ".xml"}) {
      const std::string path = data_dir + "encodings/" + p.file + ext;
      INFO(path);
      const fuzzy::EngineSpec spec = fuzzy::read_any_engine(path);
      CHECK(shown_names(spec) == p.names);
      CHECK(has_note(spec, "the file is not UTF-8: read as " + p.encoding));
      CHECK_FALSE(has_note(spec, "fuzzytrack names line"));
      // The same engine in every format: x = 0 fires only the first rule, whose term peaks at 5.
      const fuzzy::Engine engine(spec);
      fuzzy::Workspace ws = engine.make_workspace();
      std::vector<double> out(1);
      engine.evaluate(std::vector<double>{0.0}, out, ws);
      CHECK(out[0] == Approx(5.0).margin(1e-12));
      ++files;
    }
  }
  CHECK(files == 16);
}

TEST_CASE("a named encoding (--encoding) overrides the detection on every format", "[encoding]") {
  // The Polish file read as Western: ł (0xB3 in windows-1250) is ³ in windows-1252.
  fuzzy::ReadOptions western;
  western.encoding = "cp1252";
  fuzzy::ReadOptions utf8;
  utf8.encoding = "utf-8";
  for (const char* ext : {".fll", ".fcl", ".ini", ".xml"}) {
    const std::string path = data_dir + "encodings/names_cp1250" + ext;
    INFO(path);
    const fuzzy::EngineSpec forced = fuzzy::read_any_engine(path, western);
    CHECK(forced.inputs[0].display_name() == "Obs³uga");
    CHECK_FALSE(has_note(forced, "read as"));
    CHECK_THROWS_WITH(fuzzy::read_any_engine(path, utf8), Catch::Contains("not valid UTF-8"));
  }
  // The Russian file named as Cyrillic, and the Polish one read as Cyrillic (ł, 0xB3, is і).
  fuzzy::ReadOptions cyrillic;
  cyrillic.encoding = "windows-1251";
  for (const char* ext : {".fll", ".fcl", ".ini", ".xml"}) {
    INFO(ext);
    const fuzzy::EngineSpec russian = fuzzy::read_any_engine(data_dir + "encodings/names_cp1251" + ext, cyrillic);
    CHECK(shown_names(russian) == pages.back().names);
    CHECK_FALSE(has_note(russian, "read as"));
    CHECK(fuzzy::read_any_engine(data_dir + "encodings/names_cp1250" + ext, cyrillic).inputs[0].display_name() ==
          "Obsіuga");
  }
  fuzzy::ReadOptions unknown;
  unknown.encoding = "latin9";
  CHECK_THROWS_WITH(fuzzy::read_any_engine(data_dir + "encodings/names_cp1250.ini", unknown),
                    Catch::Contains("unknown encoding 'latin9'"));
}

TEST_CASE("a JSON file that is not UTF-8 is an error at its line and column, unless --encoding names one",
          "[encoding]") {
  const std::string path = data_dir + "encodings/names_cp1252.json";
  try {
    fuzzy::read_any_engine(path);
    FAIL("read a JSON file that is not UTF-8");
  } catch (const fuzzy::Error& e) {
    // Line 2 is `  "engine": {"name": "tip", "rule": ["if 'Qualité' ...`: é (0xE9) is its 49th byte.
    CHECK(e.message() ==
          "byte 0xE9 is not UTF-8: a JSON file is UTF-8 (name its encoding with --encoding to read "
          "it anyway)");
    REQUIRE(e.location());
    CHECK(e.location()->line == 2);
    CHECK(e.location()->column == 49);
  }
  fuzzy::ReadOptions western;
  western.encoding = "windows-1252";
  const fuzzy::EngineSpec spec = fuzzy::read_any_engine(path, western);
  CHECK(spec.inputs[0].display_name() == "Qualité");
  CHECK(spec.outputs[0].terms[0].display_name() == "faible");
  // Valid UTF-8 JSON reads as it is, with no note.
  const fuzzy::EngineSpec utf8 = fuzzy::read_json(fuzzy::write_json(spec), "back.json");
  CHECK(shown_names(utf8) == shown_names(spec));
  CHECK(utf8.notes.empty());
}

TEST_CASE("a UTF-8 file of every format reads with no encoding note", "[encoding]") {
  const fuzzy::EngineSpec spec = fuzzy::read_any_engine(data_dir + "encodings/names_cp1254.ini");
  for (const auto& [ext, text] :
       std::vector<std::pair<std::string, std::string>>{{"fll", fuzzy::write_fll(spec)},
                                                        {"fcl", fuzzy::write_fcl(spec)},
                                                        {"ini", fuzzy::write_ini(spec)},
                                                        {"xml", fuzzy::write_xml(spec)}}) {
    INFO(ext);
    const fuzzy::EngineSpec back = ext == "fll"   ? fuzzy::read_fll(text, "u.fll")
                                   : ext == "fcl" ? fuzzy::read_fcl(text, "u.fcl")
                                   : ext == "ini" ? fuzzy::read_ini(text, "u.ini")
                                                  : fuzzy::read_xml(text, "u.xml");
    CHECK(shown_names(back) == pages[2].names);
    CHECK(back.notes.empty());
  }
}

TEST_CASE("an XML declaration that names a code page decides the encoding; one that says UTF-8 does not",
          "[encoding]") {
  const std::string polish = bytes_of("encodings/names_cp1250.xml");
  const std::string declared = "encoding=\"windows-1250\"";
  REQUIRE(polish.find(declared) != std::string::npos);
  std::string western = polish;
  western.replace(western.find(declared), declared.size(), "encoding='cp1252'");
  const fuzzy::EngineSpec w = fuzzy::read_xml(western, "w.xml");
  CHECK(w.inputs[0].display_name() == "Obs³uga");
  CHECK(has_note(w, "read as windows-1252 (its XML declaration names it)"));
  std::string utf8 = polish;
  utf8.replace(utf8.find(declared), declared.size(), "encoding=\"UTF-8\"");
  const fuzzy::EngineSpec u = fuzzy::read_xml(utf8, "u.xml");
  CHECK(u.inputs[0].display_name() == "Obsługa");
  CHECK(has_note(u, "read as windows-1250 (chosen by its letters"));
}

TEST_CASE("the rule file a description names is decoded the same way", "[encoding]") {
  // rules_cp1250.ini is UTF-8; its rules (rules_cp1250.rules) are in windows-1250.
  const fuzzy::EngineSpec spec = fuzzy::read_any_engine(data_dir + "encodings/rules_cp1250.ini");
  CHECK(shown_names(spec) == pages[0].names);
  REQUIRE(spec.rules.size() == 2);
  REQUIRE(spec.notes.size() == 1);
  CHECK(spec.notes[0].message.find("read as windows-1250") != std::string::npos);
  CHECK(spec.notes[0].where.file.find("rules_cp1250.rules") != std::string::npos);
  const fuzzy::Engine engine(spec);
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> out(1);
  engine.evaluate(std::vector<double>{0.0}, out, ws);
  CHECK(out[0] == Approx(5.0).margin(1e-12));
  // --encoding names the rule file's encoding too: read as UTF-8 it is refused.
  fuzzy::ReadOptions utf8;
  utf8.encoding = "utf-8";
  CHECK_THROWS_WITH(fuzzy::read_any_engine(data_dir + "encodings/rules_cp1250.ini", utf8),
                    Catch::Contains("not valid UTF-8"));
}

TEST_CASE("Cyrillic text in windows-1251 is told from the Latin pages by its words", "[encoding]") {
  // Every byte from 0xC0 up is a letter on 1250, 1252, 1254 and 1251 alike (docs/formats-fis.md,
  // "Encoding"): Низко is Íčçęî on 1250, which scores 10 against 1251's 15.
  const fuzzy::Decoded low = fuzzy::decode_text("MF1='\xCD\xE8\xE7\xEA\xEE'", "");
  CHECK(low.encoding == "windows-1251");
  CHECK(low.text == "MF1='Низко'");
  CHECK(fuzzy::decode_text("\xC7\xE0\xE2\xE8\xF1\xE0\xED\xE8\xE5 \xE8 \xC2\xFB\xF1\xEE\xEA\xEE", "").text ==
        "Зависание и Высоко");
  // Accented letters between ASCII ones are Latin text: the same bytes, in words, stay on their page.
  CHECK(fuzzy::decode_text("Obs\xB3uga dobra", "").encoding == "windows-1250");
  CHECK(fuzzy::decode_text("r\xE9sultat \xE9lev\xE9", "").encoding == "windows-1252");
  CHECK(fuzzy::decode_text("S\xFD" "cakl\xFD" "k", "").encoding == "windows-1254");
  // 0x98 has no character on 1251; named, it decodes as the table says.
  CHECK(fuzzy::decode_text("\xB8\xA8\xB3\xB2\xBF\xAF\xBA\xAA\xB4\xA5", "cp1251").text == "ёЁіІїЇєЄґҐ");
  CHECK_THROWS_WITH(fuzzy::decode_text("\x98", "windows-1251"), Catch::Contains("byte 0x98 has no character in windows-1251"));
  CHECK(fuzzy::canonical_encoding("CP1251") == "windows-1251");
}
