// The mask library: an SQLite file of generative models and priority rules (thesis
// 5.5, DESIGN §6). People curate it with `augur-library`; the service reads it while it
// runs and sees another process's changes through data_version().
//
// Every write is one BEGIN IMMEDIATE transaction that validates before it changes
// anything, so a failed write leaves the library as it was, and a reader (which reads
// a model inside one read transaction) never sees half of one.
//
// Errors say what happened to which file: the disk is full, the file, its folder or its
// mount is read-only, permission denied, locked by another process, damaged, or not a
// library at all. A damaged file (SQLite's quick_check fails) is read as far as it can
// be but takes no change until it is repaired: Verify reports it, and repairing means
// saving what is readable into a fresh file (export, import) that takes its place.
//
// Thread safety: a Library is one connection, used by one thread at a time. Several
// processes may open the same file at once (WAL).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "augur/idl/library.pb.h"
#include "augur/status.h"

namespace augur::library {

// The version of the exchange format this build writes and reads.
inline constexpr std::uint32_t kFormatVersion = 1;

struct ModelSummary {
  std::string name;
  std::string description;
  bool enabled;
  int priority;
  double sampling_interval_s;
  std::vector<std::string> tags;
  std::vector<std::string> outputs;
};

enum class ImportMode {
  kAddOnly,  // a model or rule whose name is already in the library is an error
  kReplace,  // such a model or rule is replaced
};

struct VerifyReport {
  std::vector<std::string> problems;  // empty: the library is sound
  bool damaged = false;               // SQLite's integrity check failed: the file takes no change
  int models_checked = 0;
  int rules_checked = 0;
};

class Library {
 public:
  // Opens and migrates the file to the current schema. A file from a newer Augur, or
  // one that is not a library, is refused untouched; so is an empty (0-byte) file unless
  // `create`, which also creates a missing file. A file this call created is removed
  // again when the call fails (a full disk, a read-only folder).
  static Result<Library> Open(const std::string& path, bool create);

  // Closes `library` and, when its Open created the file, removes it with its -wal and
  // -shm: for a command that created a library and then failed, so that nothing is
  // left behind.
  static void Discard(Library library);

  Library(Library&&) noexcept;
  Library& operator=(Library&&) noexcept;
  ~Library();

  Result<std::vector<ModelSummary>> List();
  Result<v1::Model> Get(const std::string& name);
  Result<std::vector<v1::Model>> GetAll();

  Status Add(const v1::Model& model);      // the name must be new
  Status Remove(const std::string& name);  // refused while a rule names the model
  Status SetEnabled(const std::string& name, bool enabled);
  Status SetPriority(const std::string& name, int priority);

  Result<std::vector<v1::Rule>> Rules();  // in evaluation order
  Status AddRule(const v1::Rule& rule);
  Status RemoveRule(const std::string& name);

  // The named models (all when empty) and, for the whole library, the rules.
  Result<v1::LibraryFile> Export(const std::vector<std::string>& names = {});
  // All or nothing: every model and rule is validated first.
  Status Import(const v1::LibraryFile& file, ImportMode mode);

  // SQLite's integrity and foreign-key checks, and every model and rule re-validated.
  Result<VerifyReport> Verify();

  // A number that changes whenever another connection commits to the file.
  Result<std::int64_t> DataVersion();

  const std::string& path() const;

 private:
  struct Impl;
  explicit Library(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The canonical form the library stores and exports: masks in output order, tags
// sorted, empty strategy and provenance cleared.
v1::Model Canonical(v1::Model model);

}  // namespace augur::library
