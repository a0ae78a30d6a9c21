// A small streaming JSON writer for the tools' --json output: objects, arrays, keys,
// strings (escaped, every control too), finite numbers in their shortest exact form,
// booleans and null. Commas are placed by the writer; the caller only opens, writes and
// closes.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "augur/printable.h"

namespace augur::json {

class Writer {
 public:
  Writer& BeginObject() { return Open('{'); }
  Writer& EndObject() { return Close('}'); }
  Writer& BeginArray() { return Open('['); }
  Writer& EndArray() { return Close(']'); }

  Writer& Key(std::string_view key) {
    Separate();
    AppendString(key);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }
  Writer& String(std::string_view value) {
    Separate();
    AppendString(value);
    return *this;
  }
  // Non-finite numbers have no JSON form; they are written as null.
  Writer& Number(double value) {
    Separate();
    if (!std::isfinite(value)) {
      out_ += "null";
      return *this;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out_.append(buffer, result.ptr);
    return *this;
  }
  Writer& Int(long long value) {
    Separate();
    out_ += std::to_string(value);
    return *this;
  }
  Writer& Bool(bool value) {
    Separate();
    out_ += value ? "true" : "false";
    return *this;
  }
  Writer& Null() {
    Separate();
    out_ += "null";
    return *this;
  }

  const std::string& str() const { return out_; }

 private:
  Writer& Open(char bracket) {
    Separate();
    out_ += bracket;
    first_.push_back(true);
    return *this;
  }
  Writer& Close(char bracket) {
    out_ += bracket;
    first_.pop_back();
    return *this;
  }
  void Separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (first_.empty()) return;
    if (!first_.back()) out_ += ", ";
    first_.back() = false;
  }
  // Controls and the characters that reorder or hide text (augur/printable.h) are
  // written as \u escapes, so a document printed on a terminal cannot act on it; a byte
  // that is not UTF-8 has no JSON form and becomes U+FFFD, so the document stays valid.
  void AppendString(std::string_view s) {
    out_ += '"';
    for (std::size_t at = 0; at < s.size();) {
      const std::size_t start = at;
      const std::optional<char32_t> c = DecodeUtf8(s, at);
      if (!c) {
        out_ += "\\ufffd";
        continue;
      }
      switch (*c) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\t': out_ += "\\t"; break;
        case '\r': out_ += "\\r"; break;
        default:
          if (NeedsEscape(*c))
            AppendEscape(*c);
          else
            out_.append(s.substr(start, at - start));
      }
    }
    out_ += '"';
  }
  // A code point as JSON spells it: \uXXXX, beyond U+FFFF as its UTF-16 surrogate pair.
  void AppendEscape(char32_t c) {
    if (c > 0xFFFF) {
      AppendEscape(0xD800 + ((c - 0x10000) >> 10));
      AppendEscape(0xDC00 + ((c - 0x10000) & 0x3FF));
      return;
    }
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
    out_ += escape;
  }

  std::string out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace augur::json
