/// \file io/encoding.cpp
/// Encoding detection and decoding to UTF-8 (fuzzy/io/encoding.hpp; the scoring is described in
/// docs/formats-fis.md, "Encoding").
#include "fuzzy/io/encoding.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/error.hpp"
#include "../text.hpp"
#include "decode.hpp"

namespace fuzzy {
namespace detail {

// Overlong forms, surrogates and code points above U+10FFFF are not UTF-8.
std::size_t invalid_utf8(std::string_view s) noexcept {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t c = 0;
    if (b < 0x80) { ++i; continue; }
    if (b >= 0xC2 && b <= 0xDF) { n = 1; c = b & 0x1FU; }
    else if (b >= 0xE0 && b <= 0xEF) { n = 2; c = b & 0x0FU; }
    else if (b >= 0xF0 && b <= 0xF4) { n = 3; c = b & 0x07U; }
    else return i;
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return i;
      const auto next = static_cast<unsigned char>(s[i + k]);
      if ((next & 0xC0U) != 0x80U) return i;
      c = (c << 6U) | (next & 0x3FU);
    }
    if ((n == 2 && (c < 0x800 || (c >= 0xD800 && c <= 0xDFFF))) || (n == 3 && (c < 0x10000 || c > 0x10FFFF)))
      return i;
    i += n + 1;
  }
  return std::string_view::npos;
}

}  // namespace detail

namespace {

using detail::invalid_utf8;

/// The upper half (bytes 0x80..0xFF) of a Windows code page as Unicode code points; 0: no character.
using UpperHalf = std::array<std::uint16_t, 128>;

constexpr UpperHalf cp1250 = {
    0x20AC, 0x0000, 0x201A, 0x0000, 0x201E, 0x2026, 0x2020, 0x2021, 0x0000, 0x2030, 0x0160, 0x2039, 0x015A, 0x0164, 0x017D, 0x0179,
    0x0000, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014, 0x0000, 0x2122, 0x0161, 0x203A, 0x015B, 0x0165, 0x017E, 0x017A,
    0x00A0, 0x02C7, 0x02D8, 0x0141, 0x00A4, 0x0104, 0x00A6, 0x00A7, 0x00A8, 0x00A9, 0x015E, 0x00AB, 0x00AC, 0x00AD, 0x00AE, 0x017B,
    0x00B0, 0x00B1, 0x02DB, 0x0142, 0x00B4, 0x00B5, 0x00B6, 0x00B7, 0x00B8, 0x0105, 0x015F, 0x00BB, 0x013D, 0x02DD, 0x013E, 0x017C,
    0x0154, 0x00C1, 0x00C2, 0x0102, 0x00C4, 0x0139, 0x0106, 0x00C7, 0x010C, 0x00C9, 0x0118, 0x00CB, 0x011A, 0x00CD, 0x00CE, 0x010E,
    0x0110, 0x0143, 0x0147, 0x00D3, 0x00D4, 0x0150, 0x00D6, 0x00D7, 0x0158, 0x016E, 0x00DA, 0x0170, 0x00DC, 0x00DD, 0x0162, 0x00DF,
    0x0155, 0x00E1, 0x00E2, 0x0103, 0x00E4, 0x013A, 0x0107, 0x00E7, 0x010D, 0x00E9, 0x0119, 0x00EB, 0x011B, 0x00ED, 0x00EE, 0x010F,
    0x0111, 0x0144, 0x0148, 0x00F3, 0x00F4, 0x0151, 0x00F6, 0x00F7, 0x0159, 0x016F, 0x00FA, 0x0171, 0x00FC, 0x00FD, 0x0163, 0x02D9,
};

constexpr UpperHalf cp1252 = {
    0x20AC, 0x0000, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0x0000, 0x017D, 0x0000,
    0x0000, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0x0000, 0x017E, 0x0178,
    0x00A0, 0x00A1, 0x00A2, 0x00A3, 0x00A4, 0x00A5, 0x00A6, 0x00A7, 0x00A8, 0x00A9, 0x00AA, 0x00AB, 0x00AC, 0x00AD, 0x00AE, 0x00AF,
    0x00B0, 0x00B1, 0x00B2, 0x00B3, 0x00B4, 0x00B5, 0x00B6, 0x00B7, 0x00B8, 0x00B9, 0x00BA, 0x00BB, 0x00BC, 0x00BD, 0x00BE, 0x00BF,
    0x00C0, 0x00C1, 0x00C2, 0x00C3, 0x00C4, 0x00C5, 0x00C6, 0x00C7, 0x00C8, 0x00C9, 0x00CA, 0x00CB, 0x00CC, 0x00CD, 0x00CE, 0x00CF,
    0x00D0, 0x00D1, 0x00D2, 0x00D3, 0x00D4, 0x00D5, 0x00D6, 0x00D7, 0x00D8, 0x00D9, 0x00DA, 0x00DB, 0x00DC, 0x00DD, 0x00DE, 0x00DF,
    0x00E0, 0x00E1, 0x00E2, 0x00E3, 0x00E4, 0x00E5, 0x00E6, 0x00E7, 0x00E8, 0x00E9, 0x00EA, 0x00EB, 0x00EC, 0x00ED, 0x00EE, 0x00EF,
    0x00F0, 0x00F1, 0x00F2, 0x00F3, 0x00F4, 0x00F5, 0x00F6, 0x00F7, 0x00F8, 0x00F9, 0x00FA, 0x00FB, 0x00FC, 0x00FD, 0x00FE, 0x00FF,
};

constexpr UpperHalf cp1254 = {
    0x20AC, 0x0000, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0x0000, 0x0000, 0x0000,
    0x0000, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0x0000, 0x0000, 0x0178,
    0x00A0, 0x00A1, 0x00A2, 0x00A3, 0x00A4, 0x00A5, 0x00A6, 0x00A7, 0x00A8, 0x00A9, 0x00AA, 0x00AB, 0x00AC, 0x00AD, 0x00AE, 0x00AF,
    0x00B0, 0x00B1, 0x00B2, 0x00B3, 0x00B4, 0x00B5, 0x00B6, 0x00B7, 0x00B8, 0x00B9, 0x00BA, 0x00BB, 0x00BC, 0x00BD, 0x00BE, 0x00BF,
    0x00C0, 0x00C1, 0x00C2, 0x00C3, 0x00C4, 0x00C5, 0x00C6, 0x00C7, 0x00C8, 0x00C9, 0x00CA, 0x00CB, 0x00CC, 0x00CD, 0x00CE, 0x00CF,
    0x011E, 0x00D1, 0x00D2, 0x00D3, 0x00D4, 0x00D5, 0x00D6, 0x00D7, 0x00D8, 0x00D9, 0x00DA, 0x00DB, 0x00DC, 0x0130, 0x015E, 0x00DF,
    0x00E0, 0x00E1, 0x00E2, 0x00E3, 0x00E4, 0x00E5, 0x00E6, 0x00E7, 0x00E8, 0x00E9, 0x00EA, 0x00EB, 0x00EC, 0x00ED, 0x00EE, 0x00EF,
    0x011F, 0x00F1, 0x00F2, 0x00F3, 0x00F4, 0x00F5, 0x00F6, 0x00F7, 0x00F8, 0x00F9, 0x00FA, 0x00FB, 0x00FC, 0x0131, 0x015F, 0x00FF,
};

constexpr UpperHalf cp1251 = {
    0x0402, 0x0403, 0x201A, 0x0453, 0x201E, 0x2026, 0x2020, 0x2021, 0x20AC, 0x2030, 0x0409, 0x2039, 0x040A, 0x040C, 0x040B, 0x040F,
    0x0452, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014, 0x0000, 0x2122, 0x0459, 0x203A, 0x045A, 0x045C, 0x045B, 0x045F,
    0x00A0, 0x040E, 0x045E, 0x0408, 0x00A4, 0x0490, 0x00A6, 0x00A7, 0x0401, 0x00A9, 0x0404, 0x00AB, 0x00AC, 0x00AD, 0x00AE, 0x0407,
    0x00B0, 0x00B1, 0x0406, 0x0456, 0x0491, 0x00B5, 0x00B6, 0x00B7, 0x0451, 0x2116, 0x0454, 0x00BB, 0x0458, 0x0405, 0x0455, 0x0457,
    0x0410, 0x0411, 0x0412, 0x0413, 0x0414, 0x0415, 0x0416, 0x0417, 0x0418, 0x0419, 0x041A, 0x041B, 0x041C, 0x041D, 0x041E, 0x041F,
    0x0420, 0x0421, 0x0422, 0x0423, 0x0424, 0x0425, 0x0426, 0x0427, 0x0428, 0x0429, 0x042A, 0x042B, 0x042C, 0x042D, 0x042E, 0x042F,
    0x0430, 0x0431, 0x0432, 0x0433, 0x0434, 0x0435, 0x0436, 0x0437, 0x0438, 0x0439, 0x043A, 0x043B, 0x043C, 0x043D, 0x043E, 0x043F,
    0x0440, 0x0441, 0x0442, 0x0443, 0x0444, 0x0445, 0x0446, 0x0447, 0x0448, 0x0449, 0x044A, 0x044B, 0x044C, 0x044D, 0x044E, 0x044F,
};

/// A code page with the letters its languages use most: `typical` letters score 3 (they are what
/// tells the page apart), `common` ones 2 (docs/formats-fis.md, "Encoding").
struct CodePage {
  std::string_view name;
  const UpperHalf* table;
  std::u16string_view typical;
  std::u16string_view common;
  bool cyrillic = false;  ///< its letters are scored by the words they make (score)
};

// Western (windows-1252): French, German, Spanish, Portuguese, Italian, Scandinavian letters.
// Central European (windows-1250): Polish, Czech, Slovak, Hungarian, Slovene, Croatian, Romanian.
// Turkish (windows-1254): the dotless i, the dotted capital I, s and g with cedilla and breve.
// Cyrillic (windows-1251): Russian letters, then Ukrainian and Belarusian ones.
constexpr CodePage pages[] = {
    {"windows-1252", &cp1252, u"", u"àáâãäåæçèéêëìíîïñòóôõöøùúûüÿßœÀÁÂÃÄÅÆÇÈÉÊËÌÍÎÏÑÒÓÔÕÖØÙÚÛÜŒ"},
    {"windows-1250", &cp1250, u"ąćęłńśźżčďěňřťůőűăĄĆĘŁŃŚŹŻČĎĚŇŘŤŮŐŰĂľĺŕĽĹŔ", u"áäéíóôöúüýšžÁÄÉÍÓÔÖÚÜÝŠŽ"},
    {"windows-1254", &cp1254, u"ıİşŞğĞ", u"çÇöÖüÜâÂîÎûÛ"},
    {"windows-1251", &cp1251,
     u"абвгдеёжзийклмнопрстуфхцчшщъыьэюяАБВГДЕЁЖЗИЙКЛМНОПРСТУФХЦЧШЩЪЫЬЭЮЯ", u"іїєґўІЇЄҐЎ", true},
};

bool is_letter(std::uint16_t c) noexcept {
  return (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7) || c == 0x192 || (c >= 0x400 && c <= 0x4FF);
}

bool is_ascii_letter(unsigned char b) noexcept { return (b >= 'A' && b <= 'Z') || (b >= 'a' && b <= 'z'); }

/// How well `bytes` read as text of the page's languages: per byte above 0x7F, 3 for a typical
/// letter, 2 for a common one, 1 for another letter, -1 for a symbol; -1 overall when a byte has
/// no character on the page. On a Cyrillic page every byte above 0x7F is a letter of other pages
/// too, so the words decide: a letter next to an ASCII letter scores -1 (a word of Cyrillic text
/// does not mix scripts, where Latin text puts its accented letters between ASCII ones) and a
/// lone one 1 (as likely a Latin page's single-letter word, e.g. French "à").
long score(std::string_view bytes, const CodePage& page) {
  long total = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto b = static_cast<unsigned char>(bytes[i]);
    if (b < 0x80) continue;
    const std::uint16_t c = (*page.table)[b - 0x80];
    if (c == 0) return -1;
    const char16_t u = static_cast<char16_t>(c);
    const bool letter = is_letter(c);
    if (page.cyrillic && letter) {
      const auto prev = static_cast<unsigned char>(i > 0 ? bytes[i - 1] : '\0');
      const auto next = static_cast<unsigned char>(i + 1 < bytes.size() ? bytes[i + 1] : '\0');
      if (is_ascii_letter(prev) || is_ascii_letter(next)) {
        total -= 1;
        continue;
      }
      if (prev < 0x80 && next < 0x80) {
        total += 1;
        continue;
      }
    }
    if (page.typical.find(u) != std::u16string_view::npos) total += 3;
    else if (page.common.find(u) != std::u16string_view::npos) total += 2;
    else if (letter) total += 1;
    else total -= 1;
  }
  return total + static_cast<long>(bytes.size());  // keeps every decodable page >= 0
}

void append_utf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

std::string hex(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

std::string decode_page(std::string_view bytes, const CodePage& page) {
  std::string out;
  out.reserve(bytes.size() + bytes.size() / 4);
  for (const char ch : bytes) {
    const auto b = static_cast<unsigned char>(ch);
    if (b < 0x80) {
      out += ch;
      continue;
    }
    const std::uint16_t c = (*page.table)[b - 0x80];
    if (c == 0) throw Error("byte " + hex(b) + " has no character in " + std::string(page.name));
    append_utf8(out, c);
  }
  return out;
}

std::string_view without_bom(std::string_view s) noexcept {
  if (s.size() >= 3 && s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  return s;
}

}  // namespace

std::vector<std::string> known_encodings() {
  std::vector<std::string> out{"utf-8"};
  for (const CodePage& p : pages) out.emplace_back(p.name);
  return out;
}

std::string canonical_encoding(std::string_view name) {
  std::string low = detail::lowercase(name);
  if (low == "utf-8" || low == "utf8") return "utf-8";
  for (const std::string_view prefix : {"windows-", "windows", "cp-", "cp"}) {
    if (low.rfind(prefix, 0) == 0) {
      low.erase(0, prefix.size());
      break;
    }
  }
  for (const CodePage& p : pages)
    if ("windows-" + low == p.name) return std::string(p.name);
  return {};
}

Decoded decode_text(std::string_view bytes, const std::string& encoding) {
  Decoded out;
  std::string name;
  if (!encoding.empty()) {
    name = canonical_encoding(encoding);
    if (name.empty()) {
      std::string known;
      for (const std::string& k : known_encodings()) known += (known.empty() ? "" : ", ") + k;
      throw Error("unknown encoding '" + encoding + "' (known: " + known + ")");
    }
    out.detected = false;
  }
  const std::string_view body = without_bom(bytes);
  if (name.empty() || name == "utf-8") {
    const std::size_t bad = invalid_utf8(body);
    if (bad == std::string_view::npos) {
      out.text = std::string(body);
      out.encoding = "utf-8";
      return out;
    }
    if (!name.empty())
      throw Error("the text is not valid UTF-8 (byte " + hex(static_cast<unsigned char>(body[bad])) + " at offset " +
                  std::to_string(bad + (bytes.size() - body.size())) + ")");
    long best = -1;
    for (const CodePage& p : pages) {
      const long s = score(body, p);
      if (s > best) {
        best = s;
        name = p.name;
      }
    }
    if (best < 0)
      throw Error("the text is neither UTF-8 (byte " + hex(static_cast<unsigned char>(body[bad])) + " at offset " +
                  std::to_string(bad + (bytes.size() - body.size())) +
                  ") nor windows-1250, -1252, -1254 or -1251 (name the encoding with --encoding)");
  }
  for (const CodePage& p : pages) {
    if (p.name == name) {
      out.text = decode_page(body, p);
      out.encoding = name;
    }
  }
  return out;
}

namespace detail {

std::string decode_engine_text(std::string_view bytes, const std::string& file, const std::string& encoding,
                               std::vector<ReadingNote>& notes) {
  Decoded decoded;
  try {
    decoded = decode_text(bytes, encoding);
  } catch (const Error& e) {
    throw Error(e.message(), SourceLocation{file, 0, 0, {}});
  }
  if (decoded.detected && decoded.encoding != "utf-8") {
    notes.push_back(ReadingNote{"the file is not UTF-8: read as " + decoded.encoding +
                                    " (chosen by its letters; --encoding names another)",
                                SourceLocation{file, 1, 1, {}}});
  }
  return std::move(decoded.text);
}

}  // namespace detail

}  // namespace fuzzy
