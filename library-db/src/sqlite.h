// A thin RAII layer over the SQLite C API with Augur's Status errors and the house
// connection settings (DESIGN §6): WAL, busy_timeout, foreign keys on. Every error says
// what happened to which file (file_errors.h): disk full, read-only, locked, damaged.
//
// Thread safety: a Database is used by one thread at a time (SQLite's serialized mode
// is not relied on); open one per thread or process.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur::library::sqlite {

class Statement {
 public:
  Status Bind(int index, std::int64_t value);
  Status Bind(int index, int value) { return Bind(index, static_cast<std::int64_t>(value)); }
  Status Bind(int index, double value);
  Status Bind(int index, std::string_view text);
  Status BindBlob(int index, std::string_view bytes);

  // Binds the arguments to parameters 1, 2, ... in order.
  template <class... Args>
  Status BindAll(const Args&... args) {
    int index = 0;
    Status status = Status::Ok();
    ((status.ok() ? (status = Bind(++index, args), 0) : 0), ...);
    return status;
  }

  // One step: true when a row is available, false when done.
  Result<bool> Step();
  // Steps to the end, for statements that return no rows.
  Status Run();
  void Reset();

  std::int64_t Int(int column) const { return sqlite3_column_int64(stmt_.get(), column); }
  double Real(int column) const { return sqlite3_column_double(stmt_.get(), column); }
  std::string Text(int column) const;
  std::string Blob(int column) const;
  bool IsNull(int column) const { return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL; }

 private:
  friend class Database;
  struct Finalize {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  Statement(sqlite3* db, sqlite3_stmt* stmt, std::string path) : db_(db), stmt_(stmt), path_(std::move(path)) {}
  Status Error(int rc, std::string_view doing) const;
  sqlite3* db_;
  std::unique_ptr<sqlite3_stmt, Finalize> stmt_;
  std::string path_;  // the library's, for the errors
};

enum class OpenMode { kReadWriteCreate, kReadWrite, kReadOnly };

class Database {
 public:
  // Opens `path` with busy_timeout and foreign keys on, and reads its header: a file
  // that is not an SQLite database is a DataLoss error naming the file. Nothing is
  // written to the file. On a read-only mount the file is opened immutable (read-only):
  // nothing can change it there, and SQLite could not create the -shm it otherwise needs
  // to read a WAL file.
  static Result<Database> Open(const std::string& path, OpenMode mode);
  // Switches the file to write-ahead logging (persistent; the first write to it).
  Status UseWal();

  Status Exec(std::string_view sql);
  Result<Statement> Prepare(std::string_view sql);
  // A statement with its parameters bound.
  template <class... Args>
  Result<Statement> Prepare(std::string_view sql, const Args&... args) {
    auto statement = Prepare(sql);
    if (!statement.ok()) return statement;
    AUGUR_RETURN_IF_ERROR(statement->BindAll(args...));
    return statement;
  }
  // The first column of the first row of a query that returns one integer.
  Result<std::int64_t> QueryInt(std::string_view sql);
  // SQLite's quick_check: DataLoss naming the file and the first problem when its
  // pages are damaged.
  Status CheckSound();

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_.get(); }

 private:
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  Database(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}
  std::string path_;
  std::unique_ptr<sqlite3, Close> db_;
};

// A transaction that rolls back unless committed. Writes use BEGIN IMMEDIATE so a
// writer waits (busy_timeout) for the lock up front instead of failing mid-way, and
// then check the file is sound: a damaged file takes no change, since a write into a
// damaged b-tree can spread the damage, until it is repaired (replaced by a sound
// file, see Library::Verify). Reads use a deferred BEGIN, which gives them one
// consistent snapshot in WAL mode.
class Transaction {
 public:
  static Result<Transaction> BeginImmediate(Database& db);
  static Result<Transaction> BeginRead(Database& db);
  Transaction(Transaction&& other) noexcept : db_(other.db_) { other.db_ = nullptr; }
  Transaction& operator=(Transaction&&) = delete;
  ~Transaction();
  Status Commit();

 private:
  explicit Transaction(Database* db) : db_(db) {}
  Database* db_;
};

}  // namespace augur::library::sqlite
