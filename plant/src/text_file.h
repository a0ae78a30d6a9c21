// Reading the plant's small text files (aircraft sets, sensor profiles) safely: a path
// that is a folder, a file far too large or a binary file is an error that says so.
//
// Thread safety: reentrant.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "augur/status.h"

namespace augur::plant::detail {

// The whole of the file at `path`; `kind` names what it should be ("parameter file").
Result<std::string> ReadSmallTextFile(const std::string& path, std::string_view kind);

// The text of a shipped NAME, or of a FILE: an argument with a '/' or ending in
// `extension` is a path. `origin` names it in the parser's messages.
struct NamedText {
  std::string text;
  std::string origin;
};
Result<NamedText> ShippedOrFile(std::string_view name_or_path, std::string_view extension,
                                Result<std::string_view> (*shipped)(std::string_view), std::string_view kind);

// `s` without the white space around it.
std::string_view Trim(std::string_view s);

// The non-empty lines of `text` without their '#' comments, each with its number.
struct TextLine {
  int number;
  std::string_view text;
};
std::vector<TextLine> SettingLines(std::string_view text);

}  // namespace augur::plant::detail
