#include "augur/library/library_reader.h"

#include <sys/stat.h>

#include <set>

#include "augur/library/model_validation.h"

namespace augur::library {

Result<std::shared_ptr<const LibrarySnapshot>> LibraryReader::Load(Library& library, std::int64_t version) {
  auto file = library.Export();  // one read transaction: models and rules agree
  if (!file.ok()) return file.status();
  auto snapshot = std::make_shared<LibrarySnapshot>();
  snapshot->version = version;
  std::set<std::string, std::less<>> names;
  for (const auto& model : file->models()) {
    names.insert(model.name());
    snapshot->all.push_back(model);
    if (!model.enabled()) continue;
    auto runnable = ToGenerativeModel(model);  // validates the model first
    if (!runnable.ok()) {
      snapshot->skipped.push_back({model.name(), runnable.status().message()});
      continue;
    }
    snapshot->models.push_back({model, std::move(runnable).value()});
  }
  for (const auto& rule : file->rules()) {
    if (Status valid = ValidateRule(rule, names); !valid.ok()) {
      snapshot->skipped_rules.push_back({rule.name(), valid.message()});
      continue;
    }
    snapshot->rules.push_back(rule);
  }
  return std::shared_ptr<const LibrarySnapshot>(std::move(snapshot));
}

std::optional<LibraryReader::FileId> LibraryReader::IdOf(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

Result<LibraryReader> LibraryReader::Open(const std::string& path) {
  const auto file = IdOf(path);  // before opening: a replacement meanwhile is reported at the first poll
  auto library = Library::Open(path, /*create=*/false);
  if (!library.ok()) return library.status();
  auto data_version = library->DataVersion();
  if (!data_version.ok()) return data_version.status();
  auto snapshot = Load(*library, 1);
  if (!snapshot.ok()) return snapshot.status();
  return LibraryReader(path, file, std::move(library).value(), *data_version, std::move(snapshot).value());
}

Result<bool> LibraryReader::Poll() {
  if (const auto now = IdOf(path_); now && now != file_) {
    file_ = now;  // reported once
    return Status::FailedPrecondition(
        path_ + " was replaced by another file while in use: the open one stays in use until a restart (change a "
                "library in use with augur-library: the old file's write-ahead log stays beside the new one)");
  }
  auto data_version = library_.DataVersion();
  if (!data_version.ok()) return data_version.status();
  if (*data_version == data_version_) return false;
  auto snapshot = Load(library_, snapshot_->version + 1);
  if (!snapshot.ok()) return snapshot.status();
  data_version_ = *data_version;
  snapshot_ = std::move(snapshot).value();
  return true;
}

}  // namespace augur::library
