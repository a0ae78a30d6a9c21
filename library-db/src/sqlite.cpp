#include "sqlite.h"

#include <algorithm>
#include <cctype>

#include "file_errors.h"

namespace augur::library::sqlite {
namespace {

// `path` as an SQLite URI's path: every byte but the unreserved ones and '/' escaped,
// so '?', '#' and '%' in a file name stay part of it.
std::string UriPath(const std::string& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// The start of a statement, for the errors: its first line, at most 60 characters.
std::string Snippet(std::string_view sql) {
  sql.remove_prefix(std::min(sql.find_first_not_of(" \n"), sql.size()));
  return std::string(sql.substr(0, std::min<std::size_t>(sql.find('\n'), 60)));
}

}  // namespace

Status Statement::Error(int rc, std::string_view doing) const { return FileError(db_, rc, path_, doing); }

Status Statement::Bind(int index, std::int64_t value) {
  if (const int rc = sqlite3_bind_int64(stmt_.get(), index, value); rc != SQLITE_OK) return Error(rc, "binding");
  return Status::Ok();
}
Status Statement::Bind(int index, double value) {
  if (const int rc = sqlite3_bind_double(stmt_.get(), index, value); rc != SQLITE_OK) return Error(rc, "binding");
  return Status::Ok();
}
Status Statement::Bind(int index, std::string_view text) {
  if (const int rc = sqlite3_bind_text64(stmt_.get(), index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
      rc != SQLITE_OK)
    return Error(rc, "binding");
  return Status::Ok();
}
Status Statement::BindBlob(int index, std::string_view bytes) {
  if (const int rc = sqlite3_bind_blob64(stmt_.get(), index, bytes.data(), bytes.size(), SQLITE_TRANSIENT);
      rc != SQLITE_OK)
    return Error(rc, "binding");
  return Status::Ok();
}

Result<bool> Statement::Step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return Error(rc, sqlite3_stmt_readonly(stmt_.get()) ? "reading" : "writing");
}

Status Statement::Run() {
  for (;;) {
    AUGUR_ASSIGN_OR_RETURN(auto row, Step());
    if (!row) return Status::Ok();
  }
}

void Statement::Reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::string Statement::Text(int column) const {
  const auto* text = sqlite3_column_text(stmt_.get(), column);
  return text ? std::string(reinterpret_cast<const char*>(text),
                            static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), column)))
              : std::string();
}

std::string Statement::Blob(int column) const {
  const void* blob = sqlite3_column_blob(stmt_.get(), column);
  return blob ? std::string(static_cast<const char*>(blob),
                            static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), column)))
              : std::string();
}

Result<Database> Database::Open(const std::string& path, OpenMode mode) {
  int flags = SQLITE_OPEN_NOMUTEX;
  std::string name = path;
  if (mode != OpenMode::kReadWriteCreate && OnReadOnlyMount(path)) {
    flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    name = "file:" + UriPath(path) + "?immutable=1";
  } else {
    switch (mode) {
      case OpenMode::kReadWriteCreate: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE; break;
      case OpenMode::kReadWrite: flags |= SQLITE_OPEN_READWRITE; break;
      case OpenMode::kReadOnly: flags |= SQLITE_OPEN_READONLY; break;
    }
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &raw, flags, nullptr);
  Database db(path, raw);
  if (rc != SQLITE_OK) return FileError(raw, rc, path, "opening");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  // The first read of the file is here: a file that is not a database fails now.
  if (auto probe = db.QueryInt("PRAGMA schema_version"); !probe.ok()) return probe.status();
  AUGUR_RETURN_IF_ERROR(db.Exec("PRAGMA foreign_keys=ON"));
  return db;
}

Status Database::UseWal() { return Exec("PRAGMA journal_mode=WAL"); }

Status Database::Exec(std::string_view sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), std::string(sql).c_str(), nullptr, nullptr, &message);
  sqlite3_free(message);  // sqlite3_errmsg() says the same
  if (rc == SQLITE_OK) return Status::Ok();
  return FileError(db_.get(), rc, path_, "running '" + Snippet(sql) + "'");
}

Result<Statement> Database::Prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(db_.get(), sql.data(), static_cast<int>(sql.size()), &stmt, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt);
    return FileError(db_.get(), rc, path_, "preparing '" + Snippet(sql) + "'");
  }
  return Statement(db_.get(), stmt, path_);
}

Result<std::int64_t> Database::QueryInt(std::string_view sql) {
  AUGUR_ASSIGN_OR_RETURN(auto statement, Prepare(sql));
  AUGUR_ASSIGN_OR_RETURN(auto row, statement.Step());
  if (!row) return Status::Internal("'" + std::string(sql) + "' returned no row");
  return statement.Int(0);
}

Status Database::CheckSound() {
  AUGUR_ASSIGN_OR_RETURN(auto check, Prepare("PRAGMA quick_check(1)"));
  AUGUR_ASSIGN_OR_RETURN(auto row, check.Step());
  if (!row || check.Text(0) == "ok") return Status::Ok();
  std::string problem = check.Text(0);
  std::replace(problem.begin(), problem.end(), '\n', ' ');  // "*** in database main ***\nOn tree page 16 ..."
  return Status::DataLoss("the library '" + path_ + "' is damaged (SQLite's quick_check: " + problem +
                          "): it takes no changes until it is repaired; augur-library verify says how");
}

Result<Transaction> Transaction::BeginImmediate(Database& db) {
  AUGUR_RETURN_IF_ERROR(db.Exec("BEGIN IMMEDIATE"));
  Transaction transaction(&db);
  AUGUR_RETURN_IF_ERROR(db.CheckSound());
  return transaction;
}

Result<Transaction> Transaction::BeginRead(Database& db) {
  AUGUR_RETURN_IF_ERROR(db.Exec("BEGIN"));
  return Transaction(&db);
}

Transaction::~Transaction() {
  if (db_) (void)db_->Exec("ROLLBACK");
}

Status Transaction::Commit() {
  AUGUR_RETURN_IF_ERROR(db_->Exec("COMMIT"));  // on failure the destructor rolls back
  db_ = nullptr;
  return Status::Ok();
}

}  // namespace augur::library::sqlite
