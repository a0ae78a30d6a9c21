// Changing a library file as a person with the sqlite3 command line would, behind
// augur-library's back: the plain SQLite C API on the file, none of the library's
// validation.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>
#include <string_view>

namespace augur::library::testing {

// Runs `sql` (one or more statements) on the file; `blob`, when given, is bound to the
// single statement's one parameter.
inline void Sql(const std::string& path, const std::string& sql, std::string_view blob = {}) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  if (blob.empty()) {
    char* error = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
        << sql << ": " << (error ? error : "");
    sqlite3_free(error);
  } else {
    sqlite3_stmt* statement = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_bind_blob(statement, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(statement), SQLITE_DONE) << sql << ": " << sqlite3_errmsg(db);
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
}

// The SQL for "the id of model `name`".
inline std::string IdOf(const std::string& name) { return "(SELECT id FROM model WHERE name = '" + name + "')"; }

}  // namespace augur::library::testing
