// The service's view of the library (LibraryReader) against real SQLite files: it sees
// another process's change without a restart, is not fooled by a file moved over the
// open one, and does not reload a library it may only read every poll.
#include "augur/library/library_reader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "process.h"
#include "thesis_models.h"
#include "tmpfs_mount.h"
#include "unprivileged.h"

namespace augur::library {
namespace {

class LibraryReaderTest : public augur::testing::TempDirTest {
 protected:
  void Store(const std::string& path) {
    auto library = Library::Open(path, /*create=*/true);
    ASSERT_TRUE(library.ok()) << library.status().message();
    ASSERT_TRUE(library->Add(testing::ThesisB4()).ok());
  }
};

TEST_F(LibraryReaderTest, SeesAnotherProcesssChangeWithoutARestart) {
  {
    auto library = Library::Open(Path("lib.db"), true);
    ASSERT_TRUE(library->Add(testing::ThesisB4()).ok());
  }
  auto reader = LibraryReader::Open(Path("lib.db"));
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  EXPECT_EQ(reader->snapshot()->models.size(), 1u);
  EXPECT_FALSE(*reader->Poll());  // nothing changed
  const auto before = reader->snapshot();

  auto curator = Library::Open(Path("lib.db"), false);  // another connection: the CLI
  ASSERT_TRUE(curator->Add(testing::ThesisB747()).ok());
  ASSERT_TRUE(curator->SetEnabled("B4", false).ok());
  EXPECT_TRUE(*reader->Poll());
  const auto after = reader->snapshot();
  ASSERT_EQ(after->models.size(), 1u);
  EXPECT_EQ(after->models[0].stored.name(), "B747");
  EXPECT_EQ(after->models[0].model.sampling_interval_s(), 11.0);  // sintb747
  EXPECT_EQ(after->all.size(), 2u);
  EXPECT_EQ(before->models[0].stored.name(), "B4");  // an old snapshot stays as it was
}

// A file moved over the open one is not read (its pages would mix with the open
// file's write-ahead log): the open file stays in use and the replacement is reported
// once.
TEST_F(LibraryReaderTest, AFileMovedOverTheOpenOneIsReportedOnceAndNotRead) {
  {
    auto library = Library::Open(Path("lib.db"), true);
    ASSERT_TRUE(library->Add(testing::ThesisB4()).ok());
  }
  auto reader = LibraryReader::Open(Path("lib.db"));
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  {
    auto replacement = Library::Open(Path("new.db"), true);
    ASSERT_TRUE(replacement->Add(testing::ThesisB4()).ok());
    ASSERT_TRUE(replacement->Add(testing::ThesisB747()).ok());
  }
  std::filesystem::rename(Path("new.db"), Path("lib.db"));
  const auto replaced = reader->Poll();
  ASSERT_FALSE(replaced.ok());
  EXPECT_NE(replaced.status().message().find("lib.db was replaced by another file while in use"), std::string::npos)
      << replaced.status().message();
  const auto again = reader->Poll();
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_FALSE(*again);
  EXPECT_EQ(reader->snapshot()->version, 1);
  EXPECT_EQ(reader->snapshot()->models.size(), 1u);

  std::filesystem::remove(Path("lib.db"));  // gone: the open file goes on
  EXPECT_FALSE(*reader->Poll());
}

TEST_F(LibraryReaderTest, MissingLibraryIsAClearError) {
  auto reader = LibraryReader::Open(Path("none.db"));
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.status().message().find("none.db"), std::string::npos);
}

// What the service meets the second time it starts on a 0444 library as a user who may
// not write it: the first start left a -shm of the library's mode 0444 (SQLite gives it
// the library's), which SQLite can then only read, so it rebuilds a private index of
// the log for every read and counts each as a change of data_version. Such a library
// is not reloaded while unchanged, and its owner's change is still seen.
TEST_F(LibraryReaderTest, ALibraryThisUserMayOnlyReadIsNotReloadedUntilItReallyChanges) {
  std::filesystem::permissions(dir_, std::filesystem::perms::all);
  const std::string path = Path("lib.db");
  Store(path);
  ::chmod(path.c_str(), 0444);
  int results[2], go[2];
  ASSERT_EQ(::pipe(results), 0);
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the service's user; no gtest in here: the results go through the pipe
    const auto report = [&](const std::string& text) { (void)!::write(results[1], text.data(), text.size()); };
    if (!augur::testing::DropPrivileges()) _exit(1);
    { auto first = LibraryReader::Open(path); }  // the first start, stopped
    auto reader = LibraryReader::Open(path);
    if (!reader.ok()) {
      report("open: " + reader.status().message());
      _exit(1);
    }
    int reloads = 0;
    for (int poll = 0; poll < 3; ++poll) {
      const auto changed = reader->Poll();
      reloads += !changed.ok() || *changed;
    }
    report(std::to_string(reloads) + " reloads;");
    char signal = 0;
    (void)!::read(go[0], &signal, 1);
    const auto changed = reader->Poll();
    const auto* b4 = reader->snapshot()->Find("B4");
    report(changed.ok() && *changed && b4 && b4->stored.priority() == 7 ? " the change seen" : " the change missed");
    _exit(0);
  }
  ::close(results[1]);
  char text[128] = {};
  ASSERT_GT(::read(results[0], text, sizeof text - 1), 0);
  EXPECT_STREQ(text, "0 reloads;");
  struct stat shm {};
  ASSERT_EQ(::stat((path + "-shm").c_str(), &shm), 0) << "the first start left no -shm";
  EXPECT_EQ(shm.st_mode & 0777, 0444u);
  // The owner changes the library (with write permission for the while).
  for (const char* suffix : {"", "-wal", "-shm"}) ::chmod((path + suffix).c_str(), 0644);
  {
    auto owner = Library::Open(path, false);
    ASSERT_TRUE(owner.ok()) << owner.status().message();
    ASSERT_TRUE(owner->SetPriority("B4", 7).ok());
  }
  for (const char* suffix : {"", "-wal", "-shm"}) ::chmod((path + suffix).c_str(), 0444);
  ASSERT_EQ(::write(go[1], "!", 1), 1);
  std::string rest;
  for (ssize_t n; (n = ::read(results[0], text, sizeof text)) > 0;) rest.append(text, static_cast<std::size_t>(n));
  EXPECT_EQ(rest, " the change seen");
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST_F(LibraryReaderTest, ALibraryOnAReadOnlyMountIsReadAndNeverReloaded) {
  augur::testing::TmpfsMount disk(Path("disk"), 1 << 20);
  if (!disk.mounted()) GTEST_SKIP() << disk.error();
  Store(disk.Path("lib.db"));
  ASSERT_TRUE(disk.RemountReadOnly());
  auto reader = LibraryReader::Open(disk.Path("lib.db"));
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  EXPECT_NE(reader->snapshot()->Find("B4"), nullptr);
  EXPECT_FALSE(*reader->Poll());
  EXPECT_FALSE(*reader->Poll());
}

}  // namespace
}  // namespace augur::library
