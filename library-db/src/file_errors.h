// What went wrong with a library file, in words a person can act on, naming the path.
//
// SQLite says "disk I/O error", "attempt to write a readonly database" or "unable to
// open database file" for very different situations, and its code alone does not tell a
// read-only mount from a read-only folder (a read-only mount is CANTOPEN with ENOENT, a
// read-only folder READONLY_CANTINIT, a full disk IOERR_SHMSIZE with ENOSPC). So the
// system's errno and a look at the file and its folder decide:
//   disk full          SQLITE_FULL, or ENOSPC / EDQUOT behind an I/O error
//   read-only mount    the file system holding the file is mounted read-only
//   read-only file     this user may not write the file (or its -wal / -shm)
//   read-only folder   this user may not create files in its folder, where SQLite
//                      keeps the library's -wal and -shm while it is used
//   permission denied  this user may not read the file
//   locked             SQLITE_BUSY / SQLITE_LOCKED after the busy timeout
//   damaged            SQLITE_CORRUPT / SQLITE_NOTADB
// Anything else keeps SQLite's own words, still naming the path.
//
// Thread safety: reentrant; reads the file system.
#pragma once

#include <sqlite3.h>

#include <optional>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur::library::sqlite {

// How long a connection waits for another's lock before reporting "locked".
inline constexpr int kBusyTimeoutMs = 5000;

// The error for SQLite result `rc` on `db` (which may be null when the open itself
// failed), on the library at `path`, while `doing` (e.g. "opening").
Status FileError(sqlite3* db, int rc, const std::string& path, std::string_view doing);

// Why this user cannot write `path` or create files beside it (the read-only kinds
// above); nullopt when nothing stops it.
std::optional<Status> WhyNotWritable(const std::string& path);

bool FileExists(const std::string& path);

// Whether the file system holding `path` (or the folder it would be created in) is
// mounted read-only.
bool OnReadOnlyMount(const std::string& path);

}  // namespace augur::library::sqlite
