#include "augur/library/library.h"

#include <unistd.h>

#include <algorithm>
#include <map>
#include <set>

#include "augur/library/model_validation.h"
#include "file_errors.h"
#include "model_rows.h"
#include "schema.h"
#include "sqlite.h"

namespace augur::library {
namespace {

using Names = std::set<std::string, std::less<>>;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

Result<Names> ModelNames(sqlite::Database& db) {
  AUGUR_ASSIGN_OR_RETURN(auto ids, rows::ModelIds(db));
  Names names;
  for (const auto& stored : ids) names.insert(stored.name);
  return names;
}

Result<std::optional<std::int64_t>> FindId(sqlite::Database& db, const std::string& name) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("SELECT id FROM model WHERE name = ?", name));
  AUGUR_ASSIGN_OR_RETURN(auto row, s.Step());
  if (!row) return std::optional<std::int64_t>();
  return std::optional<std::int64_t>(s.Int(0));
}

Result<std::vector<v1::Rule>> LoadRules(sqlite::Database& db) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("SELECT name, definition FROM rule ORDER BY rule_order, name"));
  std::vector<v1::Rule> rules;
  for (;;) {
    AUGUR_ASSIGN_OR_RETURN(auto row, s.Step());
    if (!row) return rules;
    v1::Rule rule;
    if (!rule.ParseFromString(s.Blob(1))) return Status::DataLoss("rule " + Quoted(s.Text(0)) + " is not readable");
    rules.push_back(std::move(rule));
  }
}

Status InsertRule(sqlite::Database& db, const v1::Rule& rule) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("INSERT INTO rule (name, rule_order, definition) VALUES (?, ?, ?)",
                                            rule.name(), rule.order()));
  AUGUR_RETURN_IF_ERROR(s.BindBlob(3, rule.SerializeAsString()));
  return s.Run();
}

// The names of the rules that mention `model`, in a condition or as their target.
std::vector<std::string> RulesNaming(const std::vector<v1::Rule>& rules, const std::string& model) {
  std::vector<std::string> out;
  for (const auto& rule : rules) {
    bool names = rule.target().select_case() == v1::Selector::kModel && rule.target().model() == model;
    for (const auto& clause : rule.conditions())
      names |= clause.test_case() == v1::Clause::kOutcome && clause.outcome().model() == model;
    if (names) out.push_back(rule.name());
  }
  return out;
}

Status DeleteModel(sqlite::Database& db, std::int64_t id) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("DELETE FROM model WHERE id = ?", id));
  return s.Run();
}

Status DeleteRule(sqlite::Database& db, const std::string& name) {
  AUGUR_ASSIGN_OR_RETURN(auto s, db.Prepare("DELETE FROM rule WHERE name = ?", name));
  return s.Run();
}

}  // namespace

v1::Model Canonical(v1::Model model) {
  std::map<std::string, int> output_order;
  for (const auto& v : model.variables())
    if (v.role() == v1::ROLE_OUTPUT) output_order.emplace(v.name(), static_cast<int>(output_order.size()));
  auto* masks = model.mutable_masks();
  std::stable_sort(masks->begin(), masks->end(), [&](const auto& a, const auto& b) {
    const auto ia = output_order.find(a.output()), ib = output_order.find(b.output());
    const int oa = ia == output_order.end() ? 1 << 30 : ia->second;
    const int ob = ib == output_order.end() ? 1 << 30 : ib->second;
    return oa < ob;
  });
  std::sort(model.mutable_tags()->begin(), model.mutable_tags()->end());
  if (model.has_strategy() && model.strategy().text().empty() && model.strategy().parameters().empty())
    model.clear_strategy();
  if (model.has_provenance() && model.provenance().ByteSizeLong() == 0) model.clear_provenance();
  return model;
}

struct Library::Impl {
  sqlite::Database db;
  bool created;  // by this Open: Discard removes it
};

namespace {

// A library file and what SQLite keeps beside it.
void RemoveLibraryFiles(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) ::unlink((path + suffix).c_str());
}

// Opens, refuses what is not a library (an empty file unless `create`) and migrates.
Result<sqlite::Database> OpenAndMigrate(const std::string& path, bool create) {
  AUGUR_ASSIGN_OR_RETURN(auto db, sqlite::Database::Open(path, create ? sqlite::OpenMode::kReadWriteCreate
                                                                      : sqlite::OpenMode::kReadWrite));
  // Refuse a file we must not touch before the first write to it.
  AUGUR_ASSIGN_OR_RETURN(auto version, schema::CheckVersion(db));
  if (version == 0 && !create)
    return Status::FailedPrecondition("'" + path +
                                      "' is empty, not an Augur library (create one with augur-library "
                                      "init); it was not changed");
  if (create) AUGUR_RETURN_IF_ERROR(db.UseWal());
  if (version == 0)
    AUGUR_RETURN_IF_ERROR(schema::Migrate(db));  // a new library
  else if (version < schema::kCurrentVersion)
    AUGUR_RETURN_IF_ERROR(schema::Migrate(db).WithContext("'" + path + "' is at schema version " +
                                                          std::to_string(version) + " and must be migrated to " +
                                                          std::to_string(schema::kCurrentVersion) + " before use"));
  return db;
}

}  // namespace

Library::Library(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Library::Library(Library&&) noexcept = default;
Library& Library::operator=(Library&&) noexcept = default;
Library::~Library() = default;

const std::string& Library::path() const { return impl_->db.path(); }

Result<Library> Library::Open(const std::string& path, bool create) {
  const bool created = create && !sqlite::FileExists(path);
  auto db = OpenAndMigrate(path, create);
  if (!db.ok()) {
    if (created) RemoveLibraryFiles(path);
    return db.status();
  }
  return Library(std::make_unique<Impl>(Impl{std::move(db).value(), created}));
}

void Library::Discard(Library library) {
  const std::string path = library.path();
  const bool created = library.impl_->created;
  library.impl_.reset();  // closed first: SQLite may still write the files while it closes them
  if (created) RemoveLibraryFiles(path);
}

Result<std::vector<ModelSummary>> Library::List() {
  AUGUR_ASSIGN_OR_RETURN(auto all, GetAll());
  std::vector<ModelSummary> out;
  for (const auto& m : all) {
    ModelSummary s{m.name(),
                   m.description(),
                   m.enabled(),
                   m.priority(),
                   m.sampling_interval_s(),
                   {m.tags().begin(), m.tags().end()},
                   {}};
    for (const auto& v : m.variables())
      if (v.role() == v1::ROLE_OUTPUT) s.outputs.push_back(v.name());
    out.push_back(std::move(s));
  }
  return out;
}

Result<v1::Model> Library::Get(const std::string& name) {
  AUGUR_ASSIGN_OR_RETURN(auto read, sqlite::Transaction::BeginRead(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto id, FindId(impl_->db, name));
  if (!id) return Status::NotFound("no model " + Quoted(name) + " in " + path());
  auto model = rows::LoadModel(impl_->db, *id);
  if (!model.ok()) return model.status().WithContext("model " + Quoted(name));
  return Canonical(std::move(model).value());
}

Result<std::vector<v1::Model>> Library::GetAll() {
  AUGUR_ASSIGN_OR_RETURN(auto read, sqlite::Transaction::BeginRead(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto ids, rows::ModelIds(impl_->db));
  std::vector<v1::Model> out;
  for (const auto& stored : ids) {
    auto model = rows::LoadModel(impl_->db, stored.id);
    if (!model.ok()) return model.status().WithContext("model " + Quoted(stored.name));
    out.push_back(Canonical(std::move(model).value()));
  }
  return out;
}

Status Library::Add(const v1::Model& model) {
  v1::LibraryFile file;
  *file.add_models() = model;
  return Import(file, ImportMode::kAddOnly);
}

Status Library::Remove(const std::string& name) {
  AUGUR_ASSIGN_OR_RETURN(auto write, sqlite::Transaction::BeginImmediate(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto id, FindId(impl_->db, name));
  if (!id) return Status::NotFound("no model " + Quoted(name) + " in " + path());
  AUGUR_ASSIGN_OR_RETURN(auto rules, LoadRules(impl_->db));
  if (auto naming = RulesNaming(rules, name); !naming.empty())
    return Status::FailedPrecondition("model " + Quoted(name) + " is named by rule " + Quoted(naming.front()) +
                                      "; remove the rule first");
  AUGUR_RETURN_IF_ERROR(DeleteModel(impl_->db, *id));
  return write.Commit();
}

Status Library::SetEnabled(const std::string& name, bool enabled) {
  AUGUR_ASSIGN_OR_RETURN(auto write, sqlite::Transaction::BeginImmediate(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto s,
                         impl_->db.Prepare("UPDATE model SET enabled = ? WHERE name = ?", enabled ? 1 : 0, name));
  AUGUR_RETURN_IF_ERROR(s.Run());
  if (sqlite3_changes(impl_->db.handle()) == 0) return Status::NotFound("no model " + Quoted(name) + " in " + path());
  return write.Commit();
}

Status Library::SetPriority(const std::string& name, int priority) {
  if (priority < -kMaxPriority || priority > kMaxPriority)
    return Status::InvalidArgument("priority must be within ±" + std::to_string(kMaxPriority));
  AUGUR_ASSIGN_OR_RETURN(auto write, sqlite::Transaction::BeginImmediate(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto s, impl_->db.Prepare("UPDATE model SET priority = ? WHERE name = ?", priority, name));
  AUGUR_RETURN_IF_ERROR(s.Run());
  if (sqlite3_changes(impl_->db.handle()) == 0) return Status::NotFound("no model " + Quoted(name) + " in " + path());
  return write.Commit();
}

Result<std::vector<v1::Rule>> Library::Rules() {
  AUGUR_ASSIGN_OR_RETURN(auto read, sqlite::Transaction::BeginRead(impl_->db));
  return LoadRules(impl_->db);
}

Status Library::AddRule(const v1::Rule& rule) {
  v1::LibraryFile file;
  *file.add_rules() = rule;
  return Import(file, ImportMode::kAddOnly);
}

Status Library::RemoveRule(const std::string& name) {
  AUGUR_ASSIGN_OR_RETURN(auto write, sqlite::Transaction::BeginImmediate(impl_->db));
  AUGUR_RETURN_IF_ERROR(DeleteRule(impl_->db, name));
  if (sqlite3_changes(impl_->db.handle()) == 0) return Status::NotFound("no rule " + Quoted(name) + " in " + path());
  return write.Commit();
}

Result<v1::LibraryFile> Library::Export(const std::vector<std::string>& names) {
  v1::LibraryFile file;
  file.set_format_version(kFormatVersion);
  AUGUR_ASSIGN_OR_RETURN(auto read, sqlite::Transaction::BeginRead(impl_->db));
  if (names.empty()) {
    AUGUR_ASSIGN_OR_RETURN(auto ids, rows::ModelIds(impl_->db));
    for (const auto& stored : ids) {
      auto model = rows::LoadModel(impl_->db, stored.id);
      if (!model.ok()) return model.status().WithContext("model " + Quoted(stored.name));
      *file.add_models() = Canonical(std::move(model).value());
    }
    AUGUR_ASSIGN_OR_RETURN(auto rules, LoadRules(impl_->db));
    for (auto& rule : rules) *file.add_rules() = std::move(rule);
    return file;
  }
  for (const auto& name : names) {
    AUGUR_ASSIGN_OR_RETURN(auto id, FindId(impl_->db, name));
    if (!id) return Status::NotFound("no model " + Quoted(name) + " in " + path());
    auto model = rows::LoadModel(impl_->db, *id);
    if (!model.ok()) return model.status().WithContext("model " + Quoted(name));
    *file.add_models() = Canonical(std::move(model).value());
  }
  return file;
}

Status Library::Import(const v1::LibraryFile& file, ImportMode mode) {
  if (file.format_version() > kFormatVersion)
    return Status::FailedPrecondition("the file has format version " + std::to_string(file.format_version()) +
                                      ", newer than this Augur reads (" + std::to_string(kFormatVersion) + ")");
  AUGUR_ASSIGN_OR_RETURN(auto write, sqlite::Transaction::BeginImmediate(impl_->db));
  AUGUR_ASSIGN_OR_RETURN(auto existing, ModelNames(impl_->db));

  // Validate everything before the first change.
  Names incoming, names = existing;
  for (const auto& model : file.models()) {
    AUGUR_RETURN_IF_ERROR(ValidateModel(model));
    if (!incoming.insert(model.name()).second)
      return Status::InvalidArgument("model " + Quoted(model.name()) + " is in the file twice");
    if (existing.count(model.name()) && mode == ImportMode::kAddOnly)
      return Status::InvalidArgument("model " + Quoted(model.name()) + " is already in the library (use --replace)");
    names.insert(model.name());
  }
  AUGUR_ASSIGN_OR_RETURN(auto stored_rules, LoadRules(impl_->db));
  Names stored_rule_names, incoming_rules;
  for (const auto& rule : stored_rules) stored_rule_names.insert(rule.name());
  for (const auto& rule : file.rules()) {
    AUGUR_RETURN_IF_ERROR(ValidateRule(rule, names));
    if (!incoming_rules.insert(rule.name()).second)
      return Status::InvalidArgument("rule " + Quoted(rule.name()) + " is in the file twice");
    if (stored_rule_names.count(rule.name()) && mode == ImportMode::kAddOnly)
      return Status::InvalidArgument("rule " + Quoted(rule.name()) +
                                     " is already in the library (remove it first, or import "
                                     "with --replace)");
  }

  for (const auto& model : file.models()) {
    AUGUR_ASSIGN_OR_RETURN(auto id, FindId(impl_->db, model.name()));
    if (id) AUGUR_RETURN_IF_ERROR(DeleteModel(impl_->db, *id));
    AUGUR_RETURN_IF_ERROR(
        rows::InsertModel(impl_->db, Canonical(model)).WithContext("storing model " + Quoted(model.name())));
  }
  for (const auto& rule : file.rules()) {
    AUGUR_RETURN_IF_ERROR(DeleteRule(impl_->db, rule.name()));
    AUGUR_RETURN_IF_ERROR(InsertRule(impl_->db, rule));
  }
  return write.Commit();
}

Result<VerifyReport> Library::Verify() {
  VerifyReport report;
  AUGUR_ASSIGN_OR_RETURN(auto read, sqlite::Transaction::BeginRead(impl_->db));
  for (const char* check : {"PRAGMA integrity_check", "PRAGMA foreign_key_check"}) {
    AUGUR_ASSIGN_OR_RETURN(auto s, impl_->db.Prepare(check));
    for (;;) {
      auto row = s.Step();
      if (!row.ok()) {
        report.problems.push_back(std::string(check) + ": " + row.status().message());
        report.damaged = true;
        break;
      }
      if (!*row) break;
      std::string first = s.Text(0);
      if (first == "ok") continue;
      std::replace(first.begin(), first.end(), '\n', ' ');  // one problem a line
      report.problems.push_back(std::string(check) + ": " + first + (s.IsNull(1) ? "" : " row " + s.Text(1)));
      report.damaged |= check == std::string_view("PRAGMA integrity_check");
    }
  }
  AUGUR_ASSIGN_OR_RETURN(auto ids, rows::ModelIds(impl_->db));
  Names names;
  for (const auto& stored : ids) {
    names.insert(stored.name);
    ++report.models_checked;
    auto model = rows::LoadModel(impl_->db, stored.id);
    if (!model.ok()) {
      report.problems.push_back("model " + Quoted(stored.name) + ": " + model.status().message());
      continue;
    }
    if (Status s = ValidateModel(*model); !s.ok()) report.problems.push_back(s.message());
  }
  auto rules = LoadRules(impl_->db);
  if (!rules.ok()) {
    report.problems.push_back(rules.status().message());
    return report;
  }
  for (const auto& rule : *rules) {
    ++report.rules_checked;
    if (Status s = ValidateRule(rule, names); !s.ok()) report.problems.push_back(s.message());
  }
  return report;
}

Result<std::int64_t> Library::DataVersion() { return impl_->db.QueryInt("PRAGMA data_version"); }

}  // namespace augur::library
