#include "file_errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

namespace augur::library::sqlite {
namespace {

std::string Folder(const std::string& path) {
  const auto folder = std::filesystem::path(path).parent_path();
  return folder.empty() ? "." : folder.string();
}

// " (mode 0444)", for the messages about permissions.
std::string Mode(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  char text[24];
  std::snprintf(text, sizeof text, " (mode %04o)", static_cast<unsigned>(st.st_mode & 07777));
  return text;
}

// As this process's effective user (root may write a 0444 file; nobody may write on a
// read-only mount).
bool May(const std::string& path, int what) { return ::faccessat(AT_FDCWD, path.c_str(), what, AT_EACCESS) == 0; }

}  // namespace

bool FileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

bool OnReadOnlyMount(const std::string& path) {
  struct statvfs fs {};
  const std::string where = FileExists(path) ? path : Folder(path);
  return ::statvfs(where.c_str(), &fs) == 0 && (fs.f_flag & ST_RDONLY) != 0;
}

std::optional<Status> WhyNotWritable(const std::string& path) {
  if (OnReadOnlyMount(path))
    return Status::FailedPrecondition(
        "the library '" + path + "' is on a read-only file system (mounted read-only): it can be read, not changed");
  const bool exists = FileExists(path);
  if (exists && !May(path, R_OK))
    return Status::FailedPrecondition("permission denied: this user may not read the library '" + path + "'" +
                                      Mode(path));
  if (exists && !May(path, W_OK))
    return Status::FailedPrecondition("the library '" + path + "' is read-only for this user" + Mode(path) +
                                      ": it can be read, not changed");
  for (const char* suffix : {"-wal", "-shm"})
    if (const std::string beside = path + suffix; FileExists(beside) && !May(beside, W_OK))
      return Status::FailedPrecondition("'" + beside + "' is read-only for this user" + Mode(beside) +
                                        ": SQLite must write it to change the library '" + path + "'");
  const std::string folder = Folder(path);
  if (!FileExists(folder)) return Status::NotFound("no folder '" + folder + "' for the library '" + path + "'");
  if (!May(folder, W_OK | X_OK))
    return Status::FailedPrecondition("the folder '" + folder + "' of the library '" + path +
                                      "' is read-only for this user" + Mode(folder) +
                                      ": SQLite keeps the library's -wal and -shm files beside it while it is used");
  return std::nullopt;
}

Status FileError(sqlite3* db, int rc, const std::string& path, std::string_view doing) {
  const int primary = rc & 0xff;
  const int error = db ? sqlite3_system_errno(db) : 0;
  const std::string says =
      std::string("SQLite, ") + std::string(doing) + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  if (primary == SQLITE_FULL || error == ENOSPC || error == EDQUOT)
    return Status::Internal("the disk holding the library '" + path + "' is full");
  if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM || error == EROFS ||
      error == EACCES || error == EPERM) {
    if (auto why = WhyNotWritable(path)) return *why;
    if (primary == SQLITE_CANTOPEN && !FileExists(path)) return Status::NotFound("no library at '" + path + "'");
  }
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED)
    return Status::Internal("the library '" + path + "' is locked by another process (waited " +
                            std::to_string(kBusyTimeoutMs / 1000) + " s); try again when it is done");
  if (primary == SQLITE_NOTADB)
    return Status::DataLoss("'" + path +
                            "' is not an Augur library: SQLite finds no database in it (another kind "
                            "of file, or a library damaged in its header; " +
                            says + ")");
  if (primary == SQLITE_CORRUPT)
    return Status::DataLoss("the library '" + path + "' is damaged (" + says +
                            "); augur-library verify says how to save what is readable");
  return Status::Internal("the library '" + path + "': " + says);
}

}  // namespace augur::library::sqlite
