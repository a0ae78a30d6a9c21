// A library model as rows of the SQL schema: writing one inside the caller's write
// transaction, reading one inside the caller's read transaction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "augur/idl/library.pb.h"
#include "sqlite.h"

namespace augur::library::rows {

namespace v1 = ::augur::library::v1;

Status InsertModel(sqlite::Database& db, const v1::Model& model);
// The model stored under `id`; DataLoss when its rows cannot form a model (e.g. mask
// cells edited by hand into something that is not a matrix).
Result<v1::Model> LoadModel(sqlite::Database& db, std::int64_t id);

struct StoredModel {
  std::int64_t id;
  std::string name;
};
Result<std::vector<StoredModel>> ModelIds(sqlite::Database& db);

// The text form of mask cells in the `mask` table: "-1 0 0 0 -2; -3 -4 0 0 0; 0 0 1 0 0".
std::string CellsToText(const v1::MaskMatrix& mask);
Status CellsFromText(const std::string& text, v1::MaskMatrix& mask);

}  // namespace augur::library::rows
