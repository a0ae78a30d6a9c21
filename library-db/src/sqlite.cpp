#include "sqlite.h"

namespace augur::library::sqlite {
namespace {

// How long a connection waits for another's lock before reporting "busy".
constexpr int kBusyTimeoutMs = 5000;

}  // namespace

Status Statement::Error(std::string_view what) const {
  return Status::Internal(std::string(what) + ": " + sqlite3_errmsg(db_));
}

Status Statement::Bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_.get(), index, value) != SQLITE_OK) return Error("bind");
  return Status::Ok();
}
Status Statement::Bind(int index, double value) {
  if (sqlite3_bind_double(stmt_.get(), index, value) != SQLITE_OK) return Error("bind");
  return Status::Ok();
}
Status Statement::Bind(int index, std::string_view text) {
  if (sqlite3_bind_text64(stmt_.get(), index, text.data(), text.size(), SQLITE_TRANSIENT,
                          SQLITE_UTF8) != SQLITE_OK)
    return Error("bind");
  return Status::Ok();
}
Status Statement::BindBlob(int index, std::string_view bytes) {
  if (sqlite3_bind_blob64(stmt_.get(), index, bytes.data(), bytes.size(), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    return Error("bind");
  return Status::Ok();
}

Result<bool> Statement::Step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  if (rc == SQLITE_CORRUPT || rc == SQLITE_NOTADB)
    return Status::DataLoss(std::string("the library file is damaged: ") + sqlite3_errmsg(db_));
  return Error("step");
}

Status Statement::Run() {
  for (;;) {
    auto row = Step();
    if (!row.ok()) return row.status();
    if (!*row) return Status::Ok();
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
  switch (mode) {
    case OpenMode::kReadWriteCreate: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE; break;
    case OpenMode::kReadWrite: flags |= SQLITE_OPEN_READWRITE; break;
    case OpenMode::kReadOnly: flags |= SQLITE_OPEN_READONLY; break;
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  Database db(path, raw);
  if (rc != SQLITE_OK) {
    const std::string why = raw ? sqlite3_errmsg(raw) : "out of memory";
    if (rc == SQLITE_CANTOPEN)
      return Status::NotFound("cannot open the library '" + path + "': " + why);
    return Status::Internal("cannot open the library '" + path + "': " + why);
  }
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  // The first read of the file is here: a file that is not a database fails now.
  auto probe = db.QueryInt("PRAGMA schema_version");
  if (!probe.ok())
    return Status::DataLoss("'" + path + "' is not an Augur library (not an SQLite database, "
                            "or damaged): " + probe.status().message());
  AUGUR_RETURN_IF_ERROR(db.Exec("PRAGMA foreign_keys=ON"));
  return db;
}

Status Database::UseWal() { return Exec("PRAGMA journal_mode=WAL"); }

Status Database::Exec(std::string_view sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), std::string(sql).c_str(), nullptr, nullptr, &message);
  if (rc == SQLITE_OK) return Status::Ok();
  const std::string why = message ? message : sqlite3_errmsg(db_.get());
  sqlite3_free(message);
  if ((rc & 0xff) == SQLITE_CORRUPT || (rc & 0xff) == SQLITE_NOTADB)
    return Status::DataLoss("the library file is damaged: " + why);
  return Status::Internal(why);
}

Result<Statement> Database::Prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(db_.get(), sql.data(), static_cast<int>(sql.size()), &stmt,
                                    nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt);
    const std::string why = sqlite3_errmsg(db_.get());
    if ((rc & 0xff) == SQLITE_CORRUPT || (rc & 0xff) == SQLITE_NOTADB)
      return Status::DataLoss("the library file is damaged: " + why);
    return Status::Internal("prepare '" + std::string(sql.substr(0, 60)) + "': " + why);
  }
  return Statement(db_.get(), stmt);
}

Result<std::int64_t> Database::QueryInt(std::string_view sql) {
  auto statement = Prepare(sql);
  if (!statement.ok()) return statement.status();
  auto row = statement->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::Internal("'" + std::string(sql) + "' returned no row");
  return statement->Int(0);
}

Result<Transaction> Transaction::BeginImmediate(Database& db) {
  AUGUR_RETURN_IF_ERROR(db.Exec("BEGIN IMMEDIATE"));
  return Transaction(&db);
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
