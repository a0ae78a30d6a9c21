#include "augur/printable.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <utility>

namespace augur {
namespace {

void AppendHex(std::string& out, const char* prefix, char32_t value, int digits) {
  char escape[16];
  std::snprintf(escape, sizeof escape, "%s%0*x", prefix, digits, static_cast<unsigned>(value));
  out += escape;
}

}  // namespace

std::optional<char32_t> DecodeUtf8(std::string_view text, std::size_t& at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) {
    ++at;
    return lead;
  }
  std::size_t length = 0;
  char32_t c = 0;
  if ((lead & 0xE0) == 0xC0) {
    length = 2;
    c = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3;
    c = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4;
    c = lead & 0x07;
  } else {  // a continuation byte, or a lead no code point has
    ++at;
    return std::nullopt;
  }
  if (at + length > text.size()) {
    ++at;
    return std::nullopt;
  }
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(at + k) & 0xC0) != 0x80) {
      ++at;
      return std::nullopt;
    }
    c = (c << 6) | (byte(at + k) & 0x3F);
  }
  // An overlong form would let ESC through as C0 9B; a surrogate is no scalar value.
  constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (c < kSmallest[length] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
    ++at;
    return std::nullopt;
  }
  at += length;
  return c;
}

bool NeedsEscape(char32_t c) {
  if (c < 0x20 || (c >= 0x7F && c <= 0x9F)) return true;  // C0, DEL, C1
  if (c < 0x600) return false;                            // the common case, quickly
  constexpr std::pair<char32_t, char32_t> kHiding[] = {{0x061C, 0x061C}, {0x200B, 0x200B}, {0x200E, 0x200F},
                                                       {0x2028, 0x202E}, {0x2060, 0x2064}, {0x2066, 0x2069},
                                                       {0xFEFF, 0xFEFF}, {0xFFF9, 0xFFFB}, {0xE0000, 0xE007F}};
  return std::any_of(std::begin(kHiding), std::end(kHiding),
                     [c](const auto& range) { return c >= range.first && c <= range.second; });
}

std::string Printable(std::string_view text, TextShape shape) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t start = at;
    const std::optional<char32_t> c = DecodeUtf8(text, at);
    if (!c) {
      AppendHex(out, "\\x", static_cast<unsigned char>(text[start]), 2);
      continue;
    }
    const bool kept_break = shape == TextShape::kMultiLine && (*c == '\n' || *c == '\t');
    if (!NeedsEscape(*c) || kept_break) {
      out.append(text.substr(start, at - start));
      continue;
    }
    switch (*c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (*c < 0x80)
          AppendHex(out, "\\x", *c, 2);
        else if (*c <= 0xFFFF)
          AppendHex(out, "\\u", *c, 4);
        else
          AppendHex(out, "\\U", *c, 8);
    }
  }
  return out;
}

}  // namespace augur
