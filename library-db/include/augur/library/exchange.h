// Library exchange files (idl/library.proto): binary for machines, protobuf text
// format for people. Files are untrusted: they are read with a size limit and a
// nesting limit, the text parser refuses unknown fields, and the models and rules are
// validated field by field when imported (Library::Import).
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "augur/idl/library.pb.h"
#include "augur/status.h"

namespace augur::library {

enum class FileFormat { kBinary, kText };

// Files larger than this are refused before they are parsed.
inline constexpr std::size_t kMaxExchangeFileBytes = 64u << 20;

// Text for names ending in .txtpb, .textproto or .pbtxt; binary otherwise.
FileFormat FormatForPath(std::string_view path);

Result<v1::LibraryFile> ParseLibraryFile(std::string_view bytes, FileFormat format, std::string_view origin);
std::string SerializeLibraryFile(const v1::LibraryFile& file, FileFormat format);

Result<v1::LibraryFile> ReadLibraryFile(const std::string& path, std::optional<FileFormat> format = std::nullopt);
// Writes through a temporary file, so a failure leaves no partial file.
Status WriteLibraryFile(const std::string& path, const v1::LibraryFile& file,
                        std::optional<FileFormat> format = std::nullopt);

}  // namespace augur::library
