#include "model_rows.h"

#include <charconv>
#include <map>
#include <sstream>

namespace augur::library::rows {
namespace {

const char* RoleName(v1::Role role) { return role == v1::ROLE_OUTPUT ? "output" : "input"; }
const char* PreprocessingName(v1::Preprocessing p) {
  switch (p) {
    case v1::PREPROCESSING_LEVELS: return "levels";
    case v1::PREPROCESSING_DEVIATION: return "deviation";
    default: return "raw";
  }
}
v1::Role RoleFrom(const std::string& s) { return s == "output" ? v1::ROLE_OUTPUT : v1::ROLE_INPUT; }
v1::Preprocessing PreprocessingFrom(const std::string& s) {
  if (s == "levels") return v1::PREPROCESSING_LEVELS;
  if (s == "deviation") return v1::PREPROCESSING_DEVIATION;
  return v1::PREPROCESSING_RAW;
}

std::string JoinLevels(const v1::BehaviourCount& count) {
  std::string out;
  for (auto level : count.input_levels()) out += (out.empty() ? "" : " ") + std::to_string(level);
  return out;
}

Status ParseLevels(const std::string& text, v1::BehaviourCount& count) {
  std::istringstream in(text);
  for (std::string word; in >> word;) {
    unsigned level = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), level);
    if (error != std::errc() || end != word.data() + word.size())
      return Status::DataLoss("training input_levels '" + text + "' are not levels");
    count.add_input_levels(level);
  }
  return Status::Ok();
}

Status InsertRankedMask(sqlite::Database& db, std::int64_t id, const std::string& output, int rank,
                        const v1::RankedMask& ranked) {
  AUGUR_ASSIGN_OR_RETURN(
      auto insert, db.Prepare("INSERT INTO mask (model_id, output, rank, rows, columns, cells, entropy_hm, entropy_hr, "
                              "quality) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                              id, output, rank, static_cast<std::int64_t>(ranked.mask().rows()),
                              static_cast<std::int64_t>(ranked.mask().columns()), CellsToText(ranked.mask()),
                              ranked.entropy_hm(), ranked.entropy_hr(), ranked.quality()));
  return insert.Run();
}

using Counts = google::protobuf::RepeatedPtrField<v1::BehaviourCount>;

// The behaviour tables of a mask and the SQLite tables that hold them.
struct CountTable {
  const char* name;
  const Counts& (v1::OutputMasks::*counts)() const;
  Counts* (v1::OutputMasks::*mutable_counts)();
};
constexpr CountTable kCountTables[] = {
    {"training_count", &v1::OutputMasks::training_counts, &v1::OutputMasks::mutable_training_counts},
    {"normal_count", &v1::OutputMasks::normal_counts, &v1::OutputMasks::mutable_normal_counts},
    {"sensed_training_count", &v1::OutputMasks::sensed_training_counts,
     &v1::OutputMasks::mutable_sensed_training_counts},
    {"sensed_normal_count", &v1::OutputMasks::sensed_normal_counts, &v1::OutputMasks::mutable_sensed_normal_counts},
};

// A behaviour table's counts into `table` (one of kCountTables), in order.
Status InsertCounts(sqlite::Database& db, const std::string& table, std::int64_t id, const std::string& output,
                    const Counts& counts) {
  for (int k = 0; k < counts.size(); ++k) {
    const auto& count = counts.Get(k);
    AUGUR_ASSIGN_OR_RETURN(
        auto s,
        db.Prepare("INSERT INTO " + table +
                       " (model_id, output, position, input_levels, output_level, count) VALUES (?, ?, ?, ?, ?, ?)",
                   id, output, k, JoinLevels(count), static_cast<std::int64_t>(count.output_level()),
                   static_cast<std::int64_t>(count.count())));
    AUGUR_RETURN_IF_ERROR(s.Run());
  }
  return Status::Ok();
}

}  // namespace

std::string CellsToText(const v1::MaskMatrix& mask) {
  std::string out;
  for (int i = 0; i < mask.cells_size(); ++i) {
    if (i > 0) out += (mask.columns() && i % static_cast<int>(mask.columns()) == 0) ? "; " : " ";
    out += std::to_string(mask.cells(i));
  }
  return out;
}

Status CellsFromText(const std::string& text, v1::MaskMatrix& mask) {
  mask.clear_cells();
  std::istringstream rows(text);
  unsigned row_count = 0;
  for (std::string row; std::getline(rows, row, ';'); ++row_count) {
    std::istringstream cells(row);
    unsigned in_row = 0;
    for (std::string word; cells >> word; ++in_row) {
      int value = 0;
      const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error != std::errc() || end != word.data() + word.size())
        return Status::DataLoss("mask cell '" + word + "' is not an integer");
      mask.add_cells(value);
    }
    if (in_row != mask.columns())
      return Status::DataLoss("mask row " + std::to_string(row_count + 1) + " has " + std::to_string(in_row) +
                              " cells, the mask " + std::to_string(mask.columns()) + " columns");
  }
  if (row_count != mask.rows())
    return Status::DataLoss("mask has " + std::to_string(row_count) + " rows, its header says " +
                            std::to_string(mask.rows()));
  return Status::Ok();
}

Status InsertModel(sqlite::Database& db, const v1::Model& m) {
  AUGUR_ASSIGN_OR_RETURN(auto insert,
                         db.Prepare("INSERT INTO model (name, description, sampling_interval_s, enabled, priority, "
                                    "strategy_text, provenance) VALUES (?, ?, ?, ?, ?, ?, ?)",
                                    m.name(), m.description(), m.sampling_interval_s(), m.enabled() ? 1 : 0,
                                    m.priority(), m.strategy().text()));
  AUGUR_RETURN_IF_ERROR(insert.BindBlob(7, m.provenance().SerializeAsString()));
  AUGUR_RETURN_IF_ERROR(insert.Run());
  const std::int64_t id = sqlite3_last_insert_rowid(db.handle());

  for (const auto& tag : m.tags()) {
    AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("INSERT INTO model_tag (model_id, tag) VALUES (?, ?)", id, tag));
    AUGUR_RETURN_IF_ERROR(s.Run());
  }
  for (const auto& [name, value] : m.strategy().parameters()) {
    AUGUR_ASSIGN_OR_RETURN(
        auto s, db.Prepare("INSERT INTO strategy_parameter (model_id, name, value) VALUES (?, ?, ?)", id, name, value));
    AUGUR_RETURN_IF_ERROR(s.Run());
  }
  for (const auto& e : m.excitation()) {
    AUGUR_ASSIGN_OR_RETURN(
        auto s, db.Prepare("INSERT INTO excitation (model_id, telemetry_field, rms_deviation) VALUES (?, ?, ?)", id,
                           e.telemetry_field(), e.rms_deviation()));
    AUGUR_RETURN_IF_ERROR(s.Run());
  }
  for (int position = 0; position < m.variables_size(); ++position) {
    const auto& v = m.variables(position);
    // normal_mean (schema 4) only when the model has it, so older schemas take older models.
    const std::string sql = std::string(
                                "INSERT INTO variable (model_id, position, name, role, telemetry_field, "
                                "preprocessing, levels, lower_limit, upper_limit") +
                            (v.has_normal_mean() ? ", normal_mean) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"
                                                 : ") VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    AUGUR_ASSIGN_OR_RETURN(auto s,
                           db.Prepare(sql, id, position, v.name(), std::string_view(RoleName(v.role())),
                                      v.telemetry_field(), std::string_view(PreprocessingName(v.preprocessing())),
                                      static_cast<std::int64_t>(v.levels()), v.lower_limit(), v.upper_limit()));
    if (v.has_normal_mean()) AUGUR_RETURN_IF_ERROR(s.Bind(10, v.normal_mean()));
    AUGUR_RETURN_IF_ERROR(s.Run());
    for (int k = 0; k < v.inner_landmarks_size(); ++k) {
      AUGUR_ASSIGN_OR_RETURN(auto l, db.Prepare("INSERT INTO landmark (model_id, variable_position, position, value) "
                                                "VALUES (?, ?, ?, ?)",
                                                id, position, k, v.inner_landmarks(k)));
      AUGUR_RETURN_IF_ERROR(l.Run());
    }
    for (int level = 0; level < v.normal_level_counts_size(); ++level) {
      AUGUR_ASSIGN_OR_RETURN(auto c,
                             db.Prepare("INSERT INTO normal_level_count (model_id, variable_position, level, "
                                        "count) VALUES (?, ?, ?, ?)",
                                        id, position, level, static_cast<std::int64_t>(v.normal_level_counts(level))));
      AUGUR_RETURN_IF_ERROR(c.Run());
    }
  }
  for (const auto& masks : m.masks()) {
    AUGUR_RETURN_IF_ERROR(InsertRankedMask(db, id, masks.output(), 0, masks.mask()));
    for (int k = 0; k < masks.runner_ups_size(); ++k)
      AUGUR_RETURN_IF_ERROR(InsertRankedMask(db, id, masks.output(), k + 1, masks.runner_ups(k)));
    for (const auto& table : kCountTables)
      AUGUR_RETURN_IF_ERROR(InsertCounts(db, table.name, id, masks.output(), (masks.*table.counts)()));
  }
  return Status::Ok();
}

Result<std::vector<StoredModel>> ModelIds(sqlite::Database& db) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("SELECT id, name FROM model ORDER BY name"));
  std::vector<StoredModel> out;
  for (;;) {
    AUGUR_ASSIGN_OR_RETURN(auto row, s.Step());
    if (!row) return out;
    out.push_back({s.Int(0), s.Text(1)});
  }
}

namespace {

// Reads every row of `sql` (bound to the model id) through `each`.
template <class Each>
Status ForEachRow(sqlite::Database& db, const char* sql, std::int64_t id, Each each) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare(sql, id));
  for (;;) {
    AUGUR_ASSIGN_OR_RETURN(auto row, s.Step());
    if (!row) return Status::Ok();
    AUGUR_RETURN_IF_ERROR(each(s));
  }
}

// The model's own row and what describes it: tags, strategy parameters, excitation.
Status LoadDescription(sqlite::Database& db, std::int64_t id, v1::Model& m) {
  bool found = false;
  AUGUR_RETURN_IF_ERROR(ForEachRow(db,
                                   "SELECT name, description, sampling_interval_s, enabled, priority, strategy_text, "
                                   "provenance FROM model WHERE id = ?",
                                   id, [&](sqlite::Statement& s) {
                                     found = true;
                                     m.set_name(s.Text(0));
                                     m.set_description(s.Text(1));
                                     m.set_sampling_interval_s(s.Real(2));
                                     m.set_enabled(s.Int(3) != 0);
                                     m.set_priority(static_cast<std::int32_t>(s.Int(4)));
                                     if (!s.Text(5).empty()) m.mutable_strategy()->set_text(s.Text(5));
                                     if (!m.mutable_provenance()->ParseFromString(s.Blob(6)))
                                       return Status::DataLoss("its provenance is not readable");
                                     return Status::Ok();
                                   }));
  if (!found) return Status::NotFound("no model with id " + std::to_string(id));
  AUGUR_RETURN_IF_ERROR(
      ForEachRow(db, "SELECT tag FROM model_tag WHERE model_id = ? ORDER BY tag", id, [&](sqlite::Statement& s) {
        m.add_tags(s.Text(0));
        return Status::Ok();
      }));
  AUGUR_RETURN_IF_ERROR(
      ForEachRow(db, "SELECT name, value FROM strategy_parameter WHERE model_id = ?", id, [&](sqlite::Statement& s) {
        (*m.mutable_strategy()->mutable_parameters())[s.Text(0)] = s.Real(1);
        return Status::Ok();
      }));
  return ForEachRow(db,
                    "SELECT telemetry_field, rms_deviation FROM excitation WHERE model_id = ? ORDER BY telemetry_field",
                    id, [&](sqlite::Statement& s) {
                      auto* e = m.add_excitation();
                      e->set_telemetry_field(s.Text(0));
                      e->set_rms_deviation(s.Real(1));
                      return Status::Ok();
                    });
}

// The variables in their order, each with its landmarks and normal flight's level counts.
Status LoadVariables(sqlite::Database& db, std::int64_t id, v1::Model& m) {
  // Child rows name their variable by its stored position; a hand edit can leave gaps,
  // so positions are looked up, never used as indices.
  std::map<std::int64_t, int> index_of_position;
  AUGUR_RETURN_IF_ERROR(
      ForEachRow(db,
                 "SELECT position, name, role, telemetry_field, preprocessing, levels, lower_limit, upper_limit, "
                 "normal_mean FROM variable WHERE model_id = ? ORDER BY position",
                 id, [&](sqlite::Statement& s) {
                   if (s.Int(0) != m.variables_size())
                     return Status::DataLoss("variable positions are not 0.." + std::to_string(m.variables_size()) +
                                             " (found " + std::to_string(s.Int(0)) + ")");
                   index_of_position[s.Int(0)] = m.variables_size();
                   auto* v = m.add_variables();
                   v->set_name(s.Text(1));
                   v->set_role(RoleFrom(s.Text(2)));
                   v->set_telemetry_field(s.Text(3));
                   v->set_preprocessing(PreprocessingFrom(s.Text(4)));
                   v->set_levels(static_cast<std::uint32_t>(s.Int(5)));
                   v->set_lower_limit(s.Real(6));
                   v->set_upper_limit(s.Real(7));
                   if (!s.IsNull(8)) v->set_normal_mean(s.Real(8));
                   return Status::Ok();
                 }));
  const auto variable_at = [&](std::int64_t position) -> Result<v1::Variable*> {
    const auto it = index_of_position.find(position);
    if (it == index_of_position.end())
      return Status::DataLoss("a row belongs to variable position " + std::to_string(position) +
                              ", which the model does not have");
    return m.mutable_variables(it->second);
  };
  AUGUR_RETURN_IF_ERROR(ForEachRow(db,
                                   "SELECT variable_position, value FROM landmark WHERE model_id = ? "
                                   "ORDER BY variable_position, position",
                                   id, [&](sqlite::Statement& s) {
                                     AUGUR_ASSIGN_OR_RETURN(auto v, variable_at(s.Int(0)));
                                     v->add_inner_landmarks(s.Real(1));
                                     return Status::Ok();
                                   }));
  return ForEachRow(db,
                    "SELECT variable_position, count FROM normal_level_count WHERE model_id = ? "
                    "ORDER BY variable_position, level",
                    id, [&](sqlite::Statement& s) {
                      AUGUR_ASSIGN_OR_RETURN(auto v, variable_at(s.Int(0)));
                      v->add_normal_level_counts(static_cast<std::uint64_t>(s.Int(1)));
                      return Status::Ok();
                    });
}

// The masks of each output, in the order of the outputs and rank 0 first, with the
// behaviour counts of the training and the normal flight; after the variables, which
// name the outputs.
Status LoadMasks(sqlite::Database& db, std::int64_t id, v1::Model& m) {
  std::map<std::string, v1::OutputMasks*> by_output;
  for (const auto& v : m.variables())
    if (v.role() == v1::ROLE_OUTPUT) {
      auto* entry = m.add_masks();
      entry->set_output(v.name());
      by_output[v.name()] = entry;
    }
  AUGUR_RETURN_IF_ERROR(ForEachRow(
      db,
      "SELECT output, rank, rows, columns, cells, entropy_hm, entropy_hr, quality FROM mask "
      "WHERE model_id = ? ORDER BY output, rank",
      id, [&](sqlite::Statement& s) {
        auto it = by_output.find(s.Text(0));
        if (it == by_output.end()) return Status::DataLoss("a mask belongs to '" + s.Text(0) + "', not an output");
        v1::RankedMask* ranked = s.Int(1) == 0 ? it->second->mutable_mask() : it->second->add_runner_ups();
        ranked->mutable_mask()->set_rows(static_cast<std::uint32_t>(s.Int(2)));
        ranked->mutable_mask()->set_columns(static_cast<std::uint32_t>(s.Int(3)));
        AUGUR_RETURN_IF_ERROR(CellsFromText(s.Text(4), *ranked->mutable_mask())
                                  .WithContext("mask of '" + s.Text(0) + "' rank " + std::to_string(s.Int(1))));
        ranked->set_entropy_hm(s.Real(5));
        ranked->set_entropy_hr(s.Real(6));
        ranked->set_quality(s.Real(7));
        return Status::Ok();
      }));
  for (const auto& table : kCountTables) {
    AUGUR_RETURN_IF_ERROR(ForEachRow(db,
                                     (std::string("SELECT output, input_levels, output_level, count FROM ") +
                                      table.name + " WHERE model_id = ? ORDER BY output, position")
                                         .c_str(),
                                     id, [&](sqlite::Statement& s) {
                                       auto it = by_output.find(s.Text(0));
                                       if (it == by_output.end())
                                         return Status::DataLoss(std::string(table.name) + " rows belong to '" +
                                                                 s.Text(0) + "', not an output");
                                       auto* count = (it->second->*table.mutable_counts)()->Add();
                                       AUGUR_RETURN_IF_ERROR(ParseLevels(s.Text(1), *count));
                                       count->set_output_level(static_cast<std::uint32_t>(s.Int(2)));
                                       count->set_count(static_cast<std::uint64_t>(s.Int(3)));
                                       return Status::Ok();
                                     }));
  }
  return Status::Ok();
}

}  // namespace

Result<v1::Model> LoadModel(sqlite::Database& db, std::int64_t id) {
  v1::Model m;
  AUGUR_RETURN_IF_ERROR(LoadDescription(db, id, m));
  AUGUR_RETURN_IF_ERROR(LoadVariables(db, id, m));
  AUGUR_RETURN_IF_ERROR(LoadMasks(db, id, m));
  return m;
}

}  // namespace augur::library::rows
