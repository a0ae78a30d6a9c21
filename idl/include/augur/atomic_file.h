// Writing a file whole or not at all: the bytes go to "<path>.tmp", which is renamed
// over `path` only when every byte is written, so a failure leaves no partial file.
//
// Thread safety: reentrant (distinct paths).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur {

inline Status WriteFileAtomically(const std::string& path, std::string_view bytes) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Status::NotFound("cannot write '" + temporary + "'");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) return Status::Internal("writing '" + temporary + "' failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    return Status::Internal("cannot write '" + path + "': " + error.message());
  }
  return Status::Ok();
}

}  // namespace augur
