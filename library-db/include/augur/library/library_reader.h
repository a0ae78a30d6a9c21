// The service's view of the library: the enabled models, ready to run, and the rules,
// reloaded whenever another process (augur-library) commits a change, without a
// restart. Every model and rule is validated as `verify` does before it is used; one
// that fails (written behind the tool's back) is skipped with its name and the reason,
// and never reaches a monitor. Poll() costs one stat and one PRAGMA when nothing changed.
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

#include "augur/idl/library.pb.h"
#include "augur/library/library.h"
#include "augur/reasoning/generative_model.h"
#include "augur/status.h"

namespace augur::library {

struct LoadedModel {
  v1::Model stored;                  // as curated: tags, priority, training evidence, ...
  reasoning::GenerativeModel model;  // what the monitor runs
};

// An enabled model or a rule that failed validation at load, left out of the snapshot.
struct SkippedEntry {
  std::string name;
  std::string reason;  // names the model or rule and the field: "model 'B4': sampling_interval_s must be ..."
};

struct LibrarySnapshot {
  std::int64_t version = 0;                 // increases with every reload
  std::vector<LoadedModel> models;          // the enabled ones that passed validation, by name
  std::vector<v1::Model> all;               // every model, for the priority rules
  std::vector<v1::Rule> rules;              // the valid ones
  std::vector<SkippedEntry> skipped;        // enabled models that failed validation
  std::vector<SkippedEntry> skipped_rules;  // rules that failed validation

  // The enabled, loaded model of that name; nullptr when there is none.
  const LoadedModel* Find(std::string_view name) const {
    for (const auto& m : models)
      if (m.stored.name() == name) return &m;
    return nullptr;
  }
  // The enabled model of that name that failed validation; nullptr when there is none.
  const SkippedEntry* FindSkipped(std::string_view name) const {
    for (const auto& s : skipped)
      if (s.name == name) return &s;
    return nullptr;
  }
};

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

  LibraryReader(std::string path, std::optional<FileId> file, Library library, std::int64_t data_version,
                std::shared_ptr<const LibrarySnapshot> s)
      : path_(std::move(path)), file_(file), library_(std::move(library)), data_version_(data_version),
        snapshot_(std::move(s)) {}
  static Result<std::shared_ptr<const LibrarySnapshot>> Load(Library& library, std::int64_t version);

  std::string path_;
  std::optional<FileId> file_;  // the file the path named when last looked at
  Library library_;
  std::int64_t data_version_;
  std::shared_ptr<const LibrarySnapshot> snapshot_;
};

}  // namespace augur::library
