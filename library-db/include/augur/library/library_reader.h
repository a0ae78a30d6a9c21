// The service's view of the library: the enabled models, ready to run, and the rules,
// reloaded whenever another process (augur-library) commits a change, without a
// restart. Every model and rule is validated as `verify` does before it is used; one
// that fails (written behind the tool's back) is skipped with its name and the reason,
// and never reaches a monitor. Poll() costs one stat and one PRAGMA when nothing changed.
//
// A library this user may read but not write, with a -shm it cannot write (a 0444 file
// whose -shm its owner left), makes SQLite rebuild a private index of the write-ahead
// log for every read and count each rebuild as a change of PRAGMA data_version. So a
// change of data_version is believed only when the files changed too (the database's
// and the log's size and time, and the log's salts, which change when it restarts);
// otherwise such a file would be "reloaded" every poll.
//
// A file moved over the open one (`mv new.db library.db`) is not followed: in WAL mode
// the open file's write-ahead log stays under the path's name, and a connection to the
// new file would read the old file's pages from it. The reader keeps the open file and
// reports the replacement once; a restart takes the new file (the last connection to
// close folds the log into the old file and removes it).
//
// A snapshot is immutable and shared: a consultation keeps using the snapshot it
// started with while a newer one is loaded.
//
// Thread safety: one thread polls; snapshots may be read from any thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "augur/library/library.h"
#include "augur/library/snapshot.h"
#include "augur/status.h"

namespace augur::library {

class LibraryReader {
 public:
  // Opens the library and loads the first snapshot; a library that cannot be opened
  // is an error (the service refuses to start).
  static Result<LibraryReader> Open(const std::string& path);

  // Reloads when another connection committed since the last load. True when a new
  // snapshot was loaded. A failed reload keeps the previous snapshot. The first poll
  // after the path came to name another file is an error saying so.
  Result<bool> Poll();

  std::shared_ptr<const LibrarySnapshot> snapshot() const { return snapshot_; }

 private:
  // Which file a path names: device and inode.
  struct FileId {
    std::uint64_t device = 0, inode = 0;
    bool operator==(const FileId&) const = default;
  };
  static std::optional<FileId> IdOf(const std::string& path);

  // The library's files as seen from outside: any commit changes the write-ahead log's
  // size, or its salts when the log restarts; a checkpoint changes the database.
  struct FileStamp {
    std::optional<FileId> file;
    std::int64_t size = 0, mtime_ns = 0;
    std::int64_t log_size = 0, log_mtime_ns = 0;
    std::uint64_t log_salts = 0;
    bool operator==(const FileStamp&) const = default;
  };
  static FileStamp StampOf(const std::string& path);

  LibraryReader(std::string path, FileStamp stamp, Library library, std::int64_t data_version,
                std::shared_ptr<const LibrarySnapshot> s)
      : path_(std::move(path)),
        file_(stamp.file),
        stamp_(stamp),
        library_(std::move(library)),
        data_version_(data_version),
        snapshot_(std::move(s)) {}
  static Result<std::shared_ptr<const LibrarySnapshot>> Load(Library& library, std::int64_t version);

  std::string path_;
  std::optional<FileId> file_;  // the file the path named when last looked at
  FileStamp stamp_;             // the files as they were just before the snapshot was read
  Library library_;
  std::int64_t data_version_;
  std::shared_ptr<const LibrarySnapshot> snapshot_;
};

}  // namespace augur::library
