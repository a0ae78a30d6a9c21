// The library's SQL schema and its forward migrations (PRAGMA user_version).
//
// Version 1 holds the models, their variables, recodings and masks, tags, strategy
// and the priority rules. Version 2 adds what consultation needs from training: the
// behaviour counts of each mask on its training flight and the level distribution of
// each variable on its normal flight.
#pragma once

#include "sqlite.h"

namespace augur::library::schema {

inline constexpr int kCurrentVersion = 4;

// Brings the file to kCurrentVersion, one migration per transaction. A file from a
// newer Augur (user_version > kCurrentVersion) is refused, untouched.
Status Migrate(sqlite::Database& db);

// Applies the migrations up to `version` only: for tests of the migration path.
Status MigrateTo(sqlite::Database& db, int version);

// The version of an open file, refusing one newer than this build knows and an SQLite
// database that is not a library. Reads only.
Result<int> CheckVersion(sqlite::Database& db);

}  // namespace augur::library::schema
