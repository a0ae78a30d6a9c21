// What augur-library says when the file, its folder or its disk is the problem: real
// processes on real files, a small tmpfs for the full disk and the read-only mount,
// and an unprivileged user for the permissions (unprivileged.h). Each situation gets
// its own words, with the path, instead of "not an Augur library"; a command that fails
// leaves no file it created, and a command that only reads turns nothing into a library.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "process.h"
#include "tmpfs_mount.h"
#include "unprivileged.h"

namespace augur::testing {
namespace {

class LibraryFileErrors : public TempDirTest {
 protected:
  // augur-library on `db`, as the test's user or as an unprivileged one.
  ToolRun Library(const std::string& arguments, const std::string& db, bool unprivileged = false) {
    return RunTool((unprivileged ? AsUnprivileged() : "") + AUGUR_LIBRARY_BIN, arguments + " --db " + db);
  }
  // A library of the thesis's five models at `db`, learned once per test program.
  void Bootstrapped(const std::string& db) {
    struct Learned {
      std::string path = (std::filesystem::temp_directory_path() / ("augur_" + std::to_string(::getpid()) + ".db"));
      Learned() { EXPECT_EQ(RunTool(AUGUR_LIBRARY_BIN, "bootstrap --db " + path, false).exit_code, 0); }
      ~Learned() { std::filesystem::remove(path); }
    };
    static const Learned learned;
    std::filesystem::copy_file(learned.path, db, std::filesystem::copy_options::overwrite_existing);
  }
  void SkipUnlessUnprivilegedShell() {
    if (!UnprivilegedShellAvailable()) GTEST_SKIP() << "setpriv is missing: cannot run the tool as nobody";
  }
};

bool Exists(const std::string& path) { return std::filesystem::exists(path); }

// Where the root page of `table` (or index) starts in the file, and its number.
std::pair<std::int64_t, std::int64_t> PageOf(const std::string& path, const std::string& table) {
  sqlite3* db = nullptr;
  sqlite3_stmt* query = nullptr;
  std::int64_t page = 0, bytes = 0;
  if (sqlite3_open(path.c_str(), &db) == SQLITE_OK &&
      sqlite3_prepare_v2(db,
                         "SELECT rootpage, (SELECT page_size FROM pragma_page_size) FROM sqlite_schema WHERE name = ?",
                         -1, &query, nullptr) == SQLITE_OK &&
      sqlite3_bind_text(query, 1, table.c_str(), -1, SQLITE_TRANSIENT) == SQLITE_OK &&
      sqlite3_step(query) == SQLITE_ROW) {
    page = sqlite3_column_int64(query, 0);
    bytes = sqlite3_column_int64(query, 1);
  }
  sqlite3_finalize(query);
  sqlite3_close(db);
  return {(page - 1) * bytes, page};
}

TEST_F(LibraryFileErrors, AFullDiskIsSaidAndABootstrapOnItLeavesNoFile) {
  TmpfsMount disk(Path("disk"), 1 << 20);
  if (!disk.mounted()) GTEST_SKIP() << disk.error();
  Bootstrapped(disk.Path("lib.db"));
  ASSERT_TRUE(disk.Fill());
  const std::string full = "the disk holding the library '" + disk.Path("new.db") + "' is full";
  ToolRun run = Library("bootstrap", disk.Path("new.db"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("augur-library: " + full + "\n"), std::string::npos) << run.output;
  EXPECT_FALSE(Exists(disk.Path("new.db"))) << "a failed bootstrap left its file";
  EXPECT_FALSE(Exists(disk.Path("new.db-wal")));
  run = Library("init", disk.Path("new.db"));
  EXPECT_EQ(run.output, "augur-library: " + full + "\n");
  EXPECT_FALSE(Exists(disk.Path("new.db")));

  run = Library("priority B4 3", disk.Path("lib.db"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output, "augur-library: the disk holding the library '" + disk.Path("lib.db") + "' is full\n");
  disk.Empty();
  EXPECT_NE(Library("list", disk.Path("lib.db")).output.find("B4               enabled         0        6 s"),
            std::string::npos)
      << "the priority changed";
}

TEST_F(LibraryFileErrors, AReadOnlyMountIsSaidAndTheLibraryOnItStillReads) {
  TmpfsMount disk(Path("disk"), 1 << 20);
  if (!disk.mounted()) GTEST_SKIP() << disk.error();
  Bootstrapped(disk.Path("lib.db"));
  ASSERT_TRUE(disk.RemountReadOnly());
  const ToolRun write = Library("priority B4 3", disk.Path("lib.db"));
  EXPECT_EQ(write.exit_code, 2);
  EXPECT_EQ(write.output, "augur-library: the library '" + disk.Path("lib.db") +
                              "' is on a read-only file system (mounted read-only): it can be read, not changed\n");
  const ToolRun list = Library("list", disk.Path("lib.db"));
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("B747             enabled         0       11 s"), std::string::npos) << list.output;
  EXPECT_EQ(Library("verify", disk.Path("lib.db")).exit_code, 0);
  const ToolRun init = Library("init", disk.Path("new.db"));
  EXPECT_EQ(init.output, "augur-library: the library '" + disk.Path("new.db") +
                             "' is on a read-only file system (mounted read-only): it can be read, not changed\n");
}

TEST_F(LibraryFileErrors, AReadOnlyFileIsSaidAndStillReads) {
  SkipUnlessUnprivilegedShell();
  std::filesystem::permissions(dir_, std::filesystem::perms::all);  // the folder is not the problem
  Bootstrapped(Path("lib.db"));
  std::filesystem::permissions(Path("lib.db"), std::filesystem::perms::owner_read | std::filesystem::perms::group_read |
                                                   std::filesystem::perms::others_read);
  const ToolRun write = Library("priority B4 3", Path("lib.db"), /*unprivileged=*/true);
  EXPECT_EQ(write.exit_code, 2);
  EXPECT_EQ(write.output, "augur-library: the library '" + Path("lib.db") +
                              "' is read-only for this user (mode 0444): it can be read, not changed\n");
  const ToolRun list = Library("list", Path("lib.db"), true);
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("B4               enabled         0        6 s"), std::string::npos) << list.output;
}

TEST_F(LibraryFileErrors, AReadOnlyFolderIsSaidAndAnInitInItLeavesNoFile) {
  SkipUnlessUnprivilegedShell();
  Bootstrapped(Path("lib.db"));
  std::filesystem::permissions(Path("lib.db"), std::filesystem::perms::all);  // the file is not the problem
  ::chmod(dir_.c_str(), 0555);
  struct Writable {  // again at the end, whatever failed, so that the folder can be removed
    std::string folder;
    ~Writable() { ::chmod(folder.c_str(), 0755); }
  } writable{dir_.string()};
  const std::string folder = "the folder '" + dir_.string() + "' of the library '";
  const std::string why =
      "' is read-only for this user (mode 0555): SQLite keeps the library's -wal and -shm files "
      "beside it while it is used\n";
  for (const char* command : {"priority B4 3", "list"}) {
    const ToolRun run = Library(command, Path("lib.db"), true);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_EQ(run.output, "augur-library: " + folder + Path("lib.db") + why) << command;
  }
  const ToolRun init = Library("init", Path("new.db"), true);
  EXPECT_EQ(init.output, "augur-library: " + folder + Path("new.db") + why);
  EXPECT_FALSE(Exists(Path("new.db")));
}

TEST_F(LibraryFileErrors, AFileThisUserMayNotReadIsPermissionDenied) {
  SkipUnlessUnprivilegedShell();
  Bootstrapped(Path("lib.db"));
  ::chmod(Path("lib.db").c_str(), 0);
  const ToolRun run = Library("list", Path("lib.db"), true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, "augur-library: permission denied: this user may not read the library '" + Path("lib.db") +
                            "' (mode 0000)\n");
}

TEST_F(LibraryFileErrors, ALibraryAnotherProcessHoldsIsLockedAfterTheBusyTimeout) {
  Bootstrapped(Path("lib.db"));
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(Path("lib.db").c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const ToolRun run = Library("priority B4 3", Path("lib.db"));
  sqlite3_close(holder);  // rolls back
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output, "augur-library: the library '" + Path("lib.db") +
                            "' is locked by another process (waited 5 s); try again when it is done\n");
}

TEST_F(LibraryFileErrors, ADamagedFileTakesNoChangeAndVerifySaysHowToRepairIt) {
  Bootstrapped(Path("lib.db"));
  ASSERT_EQ(Library("rules add slow --when 'mean_airspeed_ft_s<350' --target model:B747 --effect first", Path("lib.db"))
                .exit_code,
            0);
  // Garbage over the cells of the rule names' index: the models and the rule stay readable.
  const auto [offset, page] = PageOf(Path("lib.db"), "sqlite_autoindex_rule_1");
  ASSERT_GT(offset, 0);
  {
    std::fstream file(Path("lib.db"), std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(offset + 8);  // past the page header's first bytes
    file << std::string(64, '\xff');
  }
  const ToolRun write = Library("priority B4 3", Path("lib.db"));
  EXPECT_EQ(write.exit_code, 2);
  EXPECT_NE(write.output.find("augur-library: the library '" + Path("lib.db") +
                              "' is damaged (SQLite's quick_check: *** in database main *** On tree page " +
                              std::to_string(page) + " cell 0: "),
            std::string::npos)
      << write.output;
  EXPECT_NE(write.output.find("): it takes no changes until it is repaired; augur-library verify says how\n"),
            std::string::npos)
      << write.output;

  const ToolRun verify = Library("verify", Path("lib.db"));
  EXPECT_EQ(verify.exit_code, 1);
  EXPECT_NE(verify.output.find("the file is damaged and takes no changes."), std::string::npos) << verify.output;
  // The repair verify prints, followed.
  ASSERT_EQ(Library("export --output " + Path("saved.binpb"), Path("lib.db")).exit_code, 0);
  ASSERT_EQ(Library("import " + Path("saved.binpb"), Path("repaired.db")).exit_code, 0);
  const ToolRun sound = Library("verify", Path("repaired.db"));
  EXPECT_EQ(sound.exit_code, 0) << sound.output;
  EXPECT_EQ(sound.output, "5 model(s), 1 rule(s) checked: sound\n");
  EXPECT_EQ(Library("priority B4 3", Path("repaired.db")).exit_code, 0);
}

TEST_F(LibraryFileErrors, AnEmptyFileIsNotALibraryToACommandThatOnlyReadsNorToAWrite) {
  std::ofstream(Path("empty.db")).close();
  for (const char* command : {"list", "show B4", "export", "verify", "rules list", "priority B4 3"}) {
    const ToolRun run = Library(command, Path("empty.db"));
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_EQ(run.output, "augur-library: '" + Path("empty.db") +
                              "' is empty, not an Augur library (create one with augur-library init); it was not "
                              "changed\n")
        << command;
    EXPECT_EQ(std::filesystem::file_size(Path("empty.db")), 0u) << command;
  }
  EXPECT_EQ(Library("init", Path("empty.db")).exit_code, 0);  // what init is for
  EXPECT_EQ(Library("verify", Path("empty.db")).output, "0 model(s), 0 rule(s) checked: sound\n");
}

}  // namespace
}  // namespace augur::testing
