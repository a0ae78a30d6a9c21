#include "augur/library/library_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <set>

#include "augur/library/model_validation.h"

namespace augur::library {
namespace {

std::int64_t Nanoseconds(const struct timespec& t) { return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec; }

// The two salts of a write-ahead log's header (bytes 16..23): new whenever the log
// restarts from its first frame, so a restarted log of the old size still differs.
std::uint64_t LogSalts(const std::string& log) {
  const int fd = ::open(log.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  unsigned char salts[8] = {};
  const bool read = ::pread(fd, salts, sizeof salts, 16) == static_cast<ssize_t>(sizeof salts);
  ::close(fd);
  std::uint64_t value = 0;
  if (read) std::memcpy(&value, salts, sizeof value);
  return value;
}

}  // namespace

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

LibraryReader::FileStamp LibraryReader::StampOf(const std::string& path) {
  FileStamp stamp;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    stamp.file = FileId{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
    stamp.size = st.st_size;
    stamp.mtime_ns = Nanoseconds(st.st_mtim);
  }
  const std::string log = path + "-wal";
  if (::stat(log.c_str(), &st) == 0) {
    stamp.log_size = st.st_size;
    stamp.log_mtime_ns = Nanoseconds(st.st_mtim);
    stamp.log_salts = LogSalts(log);
  }
  return stamp;
}

Result<LibraryReader> LibraryReader::Open(const std::string& path) {
  // Before opening and reading: a replacement or a commit meanwhile is seen at the first poll.
  const FileStamp stamp = StampOf(path);
  AUGUR_ASSIGN_OR_RETURN(auto library, Library::Open(path, /*create=*/false));
  AUGUR_ASSIGN_OR_RETURN(auto data_version, library.DataVersion());
  AUGUR_ASSIGN_OR_RETURN(auto snapshot, Load(library, 1));
  return LibraryReader(path, stamp, std::move(library), data_version, std::move(snapshot));
}

Result<bool> LibraryReader::Poll() {
  if (const auto now = IdOf(path_); now && now != file_) {
    file_ = now;  // reported once
    return Status::FailedPrecondition(
        path_ +
        " was replaced by another file while in use: the open one stays in use until a restart (change a "
        "library in use with augur-library: the old file's write-ahead log stays beside the new one)");
  }
  AUGUR_ASSIGN_OR_RETURN(auto data_version, library_.DataVersion());
  if (data_version == data_version_) return false;
  const FileStamp stamp = StampOf(path_);  // before the read, as in Open
  if (stamp == stamp_) {                   // a private index rebuilt (see the header), not a commit
    data_version_ = data_version;
    return false;
  }
  AUGUR_ASSIGN_OR_RETURN(auto snapshot, Load(library_, snapshot_->version + 1));
  data_version_ = data_version;
  stamp_ = stamp;
  snapshot_ = std::move(snapshot);
  return true;
}

}  // namespace augur::library
