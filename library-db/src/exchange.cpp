#include "augur/library/exchange.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/stubs/logging.h>
#include <google/protobuf/text_format.h>

#include <filesystem>
#include <fstream>

#include "augur/atomic_file.h"
#include "augur/text_proto.h"

namespace augur::library {
namespace {

// Deeper than the schema ever nests (LibraryFile > Rule > Clause > FeatureTest).
constexpr int kMaxNesting = 16;

}  // namespace

FileFormat FormatForPath(std::string_view path) {
  for (std::string_view ext : {".txtpb", ".textproto", ".pbtxt"})
    if (path.ends_with(ext)) return FileFormat::kText;
  return FileFormat::kBinary;
}

Result<v1::LibraryFile> ParseLibraryFile(std::string_view bytes, FileFormat format, std::string_view origin) {
  if (bytes.size() > kMaxExchangeFileBytes)
    return Status::InvalidArgument(std::string(origin) + ": larger than " +
                                   std::to_string(kMaxExchangeFileBytes >> 20) + " MiB");
  v1::LibraryFile file;
  if (format == FileFormat::kText) {
    AUGUR_ASSIGN_OR_RETURN(auto parsed,
                           ParseTextProto<v1::LibraryFile>(bytes, origin, "library text file", kMaxNesting));
    file = std::move(parsed);
  } else {
    google::protobuf::io::CodedInputStream input(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                                 static_cast<int>(bytes.size()));
    input.SetRecursionLimit(kMaxNesting);
    // Protobuf logs why to stderr (a string that is not UTF-8, say); the one line of
    // the error below is what a user sees.
    const google::protobuf::LogSilencer quiet;
    if (!file.ParseFromCodedStream(&input) || !input.ConsumedEntireMessage())
      return Status::InvalidArgument(std::string(origin) +
                                     ": not a binary library file (or one with a text that is not UTF-8; for the "
                                     "text format use a .txtpb name or --format text)");
  }
  if (file.format_version() == 0) return Status::InvalidArgument(std::string(origin) + ": format_version is missing");
  return file;
}

std::string SerializeLibraryFile(const v1::LibraryFile& file, FileFormat format) {
  std::string out;
  if (format == FileFormat::kText) {
    google::protobuf::TextFormat::Printer printer;
    printer.PrintToString(file, &out);
    return out;
  }
  // Deterministic: the same library always gives the same bytes (maps included).
  google::protobuf::io::StringOutputStream stream(&out);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.SetSerializationDeterministic(true);
  file.SerializeToCodedStream(&coded);
  coded.Trim();
  return out;
}

Result<v1::LibraryFile> ReadLibraryFile(const std::string& path, std::optional<FileFormat> format) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return Status::NotFound("'" + path + "' is not a readable file");
  const auto size = std::filesystem::file_size(path, error);
  if (error || size > kMaxExchangeFileBytes)
    return Status::InvalidArgument(path + ": larger than " + std::to_string(kMaxExchangeFileBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::NotFound("cannot read '" + path + "'");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return ParseLibraryFile(bytes, format.value_or(FormatForPath(path)), path);
}

Status WriteLibraryFile(const std::string& path, const v1::LibraryFile& file, std::optional<FileFormat> format) {
  const std::string bytes = SerializeLibraryFile(file, format.value_or(FormatForPath(path)));
  return WriteFileAtomically(path, bytes);
}

}  // namespace augur::library
