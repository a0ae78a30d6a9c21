#include "text_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "shipped_files.h"

namespace augur::plant::detail {
namespace {

// The plant's files are a few kilobytes; anything far larger is not one.
constexpr std::streamsize kMaxFileBytes = 1 << 20;

}  // namespace

Result<std::string> ReadSmallTextFile(const std::string& path, std::string_view kind) {
  const std::string what(kind);
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
    return Status::InvalidArgument("'" + path + "' is not a regular file");
  std::ifstream file(path, std::ios::binary);
  if (!file) return Status::NotFound("cannot read " + what + " '" + path + "'");
  std::string text(static_cast<std::size_t>(kMaxFileBytes) + 1, '\0');
  file.read(text.data(), kMaxFileBytes + 1);
  if (file.gcount() > kMaxFileBytes)
    return Status::InvalidArgument("'" + path + "' is larger than 1 MiB: not a " + what);
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.find('\0') != std::string::npos)
    return Status::InvalidArgument("'" + path + "' is a binary file, not a " + what);
  return text;
}

Result<NamedText> ShippedOrFile(std::string_view name_or_path, std::string_view extension,
                                Result<std::string_view> (*shipped)(std::string_view), std::string_view kind) {
  const bool is_path = name_or_path.find('/') != std::string_view::npos || name_or_path.ends_with(extension);
  if (!is_path) {
    AUGUR_ASSIGN_OR_RETURN(auto text, shipped(name_or_path));
    return NamedText{std::string(text), std::string(name_or_path)};
  }
  const std::string path(name_or_path);
  AUGUR_ASSIGN_OR_RETURN(auto text, ReadSmallTextFile(path, kind));
  return NamedText{std::move(text), path};
}

std::vector<std::string_view> NamesOf(std::span<const ShippedFile> table) {
  std::vector<std::string_view> names;
  for (const auto& file : table) names.push_back(file.name);
  return names;
}

Result<std::string_view> TextOf(std::span<const ShippedFile> table, std::string_view name, std::string_view what,
                                std::string_view extension) {
  const auto same = [](char x, char y) {
    return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
  };
  std::string known;
  for (const auto& file : table) {
    if (std::equal(file.name.begin(), file.name.end(), name.begin(), name.end(), same)) return file.text;
    known += (known.empty() ? "" : ", ") + std::string(file.name);
  }
  return Status::NotFound("unknown " + std::string(what) + " '" + std::string(name) + "' (shipped: " + known +
                          "; or give a " + std::string(extension) + " file)");
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<TextLine> SettingLines(std::string_view text) {
  std::vector<TextLine> lines;
  int number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++number;
    line = Trim(line.substr(0, line.find('#')));
    if (!line.empty()) lines.push_back({number, line});
  }
  return lines;
}

}  // namespace augur::plant::detail
