#include "schema.h"

#include <string>

namespace augur::library::schema {
namespace {

// Migration k brings a file from version k to k + 1. Never edit a released migration:
// add the next one.
constexpr const char* kMigrations[] = {
    // 0 -> 1
    R"sql(
CREATE TABLE model (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  description TEXT NOT NULL,
  sampling_interval_s REAL NOT NULL CHECK (sampling_interval_s > 0),
  enabled INTEGER NOT NULL CHECK (enabled IN (0, 1)),
  priority INTEGER NOT NULL,
  strategy_text TEXT NOT NULL,
  provenance BLOB NOT NULL               -- augur.library.v1.Provenance, serialized
) STRICT;

CREATE TABLE model_tag (
  model_id INTEGER NOT NULL REFERENCES model (id) ON DELETE CASCADE,
  tag TEXT NOT NULL,
  PRIMARY KEY (model_id, tag)
) STRICT;

CREATE TABLE strategy_parameter (
  model_id INTEGER NOT NULL REFERENCES model (id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (model_id, name)
) STRICT;

CREATE TABLE variable (
  model_id INTEGER NOT NULL REFERENCES model (id) ON DELETE CASCADE,
  position INTEGER NOT NULL,            -- the column in the source model
  name TEXT NOT NULL,
  role TEXT NOT NULL CHECK (role IN ('input', 'output')),
  telemetry_field TEXT NOT NULL,
  preprocessing TEXT NOT NULL CHECK (preprocessing IN ('levels', 'deviation', 'raw')),
  levels INTEGER NOT NULL CHECK (levels >= 2),
  lower_limit REAL NOT NULL,
  upper_limit REAL NOT NULL,
  PRIMARY KEY (model_id, position),
  UNIQUE (model_id, name)
) STRICT;

CREATE TABLE landmark (
  model_id INTEGER NOT NULL,
  variable_position INTEGER NOT NULL,
  position INTEGER NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (model_id, variable_position, position),
  FOREIGN KEY (model_id, variable_position)
    REFERENCES variable (model_id, position) ON DELETE CASCADE
) STRICT;

CREATE TABLE mask (
  model_id INTEGER NOT NULL REFERENCES model (id) ON DELETE CASCADE,
  output TEXT NOT NULL,
  rank INTEGER NOT NULL CHECK (rank >= 0),   -- 0: the mask forecast with; 1..: runner-ups
  rows INTEGER NOT NULL,
  columns INTEGER NOT NULL,
  cells TEXT NOT NULL,                  -- rows separated by ';', cells by spaces
  entropy_hm REAL NOT NULL,
  entropy_hr REAL NOT NULL,
  quality REAL NOT NULL,
  PRIMARY KEY (model_id, output, rank),
  FOREIGN KEY (model_id, output) REFERENCES variable (model_id, name) ON DELETE CASCADE
) STRICT;

CREATE TABLE rule (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  rule_order INTEGER NOT NULL,
  definition BLOB NOT NULL               -- augur.library.v1.Rule, serialized
) STRICT;
)sql",
    // 1 -> 2
    R"sql(
CREATE TABLE training_count (
  model_id INTEGER NOT NULL,
  output TEXT NOT NULL,
  position INTEGER NOT NULL,            -- keeps the training table's order
  input_levels TEXT NOT NULL,           -- the mask inputs' levels, space separated
  output_level INTEGER NOT NULL,
  count INTEGER NOT NULL CHECK (count > 0),
  PRIMARY KEY (model_id, output, position),
  FOREIGN KEY (model_id, output) REFERENCES variable (model_id, name) ON DELETE CASCADE
) STRICT;

CREATE TABLE normal_level_count (
  model_id INTEGER NOT NULL,
  variable_position INTEGER NOT NULL,
  level INTEGER NOT NULL CHECK (level >= 0),
  count INTEGER NOT NULL CHECK (count >= 0),
  PRIMARY KEY (model_id, variable_position, level),
  FOREIGN KEY (model_id, variable_position)
    REFERENCES variable (model_id, position) ON DELETE CASCADE
) STRICT;
)sql",
    // 2 -> 3
    R"sql(
CREATE TABLE excitation (
  model_id INTEGER NOT NULL REFERENCES model (id) ON DELETE CASCADE,
  telemetry_field TEXT NOT NULL,
  rms_deviation REAL NOT NULL CHECK (rms_deviation > 0),
  PRIMARY KEY (model_id, telemetry_field)
) STRICT;

CREATE TABLE normal_count (
  model_id INTEGER NOT NULL,
  output TEXT NOT NULL,
  position INTEGER NOT NULL,            -- keeps the normal table's order
  input_levels TEXT NOT NULL,           -- the mask inputs' levels, space separated
  output_level INTEGER NOT NULL,
  count INTEGER NOT NULL CHECK (count > 0),
  PRIMARY KEY (model_id, output, position),
  FOREIGN KEY (model_id, output) REFERENCES variable (model_id, name) ON DELETE CASCADE
) STRICT;
)sql",
    // 3 -> 4: the behaviour tables as noisy instruments report the same flights, and
    // where each condition puts the aircraft
    R"sql(
ALTER TABLE variable ADD COLUMN normal_mean REAL;

CREATE TABLE sensed_training_count (
  model_id INTEGER NOT NULL,
  output TEXT NOT NULL,
  position INTEGER NOT NULL,
  input_levels TEXT NOT NULL,
  output_level INTEGER NOT NULL,
  count INTEGER NOT NULL CHECK (count > 0),
  PRIMARY KEY (model_id, output, position),
  FOREIGN KEY (model_id, output) REFERENCES variable (model_id, name) ON DELETE CASCADE
) STRICT;

CREATE TABLE sensed_normal_count (
  model_id INTEGER NOT NULL,
  output TEXT NOT NULL,
  position INTEGER NOT NULL,
  input_levels TEXT NOT NULL,
  output_level INTEGER NOT NULL,
  count INTEGER NOT NULL CHECK (count > 0),
  PRIMARY KEY (model_id, output, position),
  FOREIGN KEY (model_id, output) REFERENCES variable (model_id, name) ON DELETE CASCADE
) STRICT;
)sql",
};
static_assert(std::size(kMigrations) == kCurrentVersion);

}  // namespace

Result<int> CheckVersion(sqlite::Database& db) {
  AUGUR_ASSIGN_OR_RETURN(auto version, db.QueryInt("PRAGMA user_version"));
  if (version > kCurrentVersion)
    return Status::FailedPrecondition("'" + db.path() + "' is a library of schema version " + std::to_string(version) +
                                      ", newer than this Augur understands (" + std::to_string(kCurrentVersion) +
                                      "); use a newer augur-library. The file was not changed.");
  if (version < 0) return Status::DataLoss("'" + db.path() + "' has an invalid schema version");
  if (version == 0) {
    AUGUR_ASSIGN_OR_RETURN(auto tables, db.QueryInt("SELECT count(*) FROM sqlite_schema"));
    if (tables > 0)
      return Status::FailedPrecondition("'" + db.path() +
                                        "' is an SQLite database but not an "
                                        "Augur library; it was not changed");
  }
  return static_cast<int>(version);
}

Status MigrateTo(sqlite::Database& db, int target) {
  AUGUR_ASSIGN_OR_RETURN(auto current, CheckVersion(db));
  for (int version = current; version < target; ++version) {
    AUGUR_ASSIGN_OR_RETURN(auto transaction, sqlite::Transaction::BeginImmediate(db));
    // Re-read inside the write lock: another process may have migrated meanwhile.
    AUGUR_ASSIGN_OR_RETURN(auto now, CheckVersion(db));
    if (now > version) continue;
    AUGUR_RETURN_IF_ERROR(
        db.Exec(kMigrations[version])
            .WithContext("migrating '" + db.path() + "' to schema version " + std::to_string(version + 1)));
    AUGUR_RETURN_IF_ERROR(db.Exec("PRAGMA user_version = " + std::to_string(version + 1)));
    AUGUR_RETURN_IF_ERROR(transaction.Commit());
  }
  return Status::Ok();
}

Status Migrate(sqlite::Database& db) { return MigrateTo(db, kCurrentVersion); }

}  // namespace augur::library::schema
