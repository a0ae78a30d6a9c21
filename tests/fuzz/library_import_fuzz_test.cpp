// The library import as a fuzz target (seeded_fuzz.h) over the committed corpus
// corpus/library_import/ (made by make_library_import_corpus.sh with the real tool):
// every input is either imported, and verify then finds the library sound, or refused
// with an error that names what is wrong (the file, a model, a rule or the format
// version) and leaves the library as it was. Nothing crashes or hangs (the sanitizer
// build runs this too).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "augur/library/exchange.h"
#include "augur/library/library.h"
#include "process.h"
#include "seeded_fuzz.h"

namespace augur::library {
namespace {

class LibraryImportFuzz : public augur::testing::TempDirTest {
 protected:
  // A library of the corpus's small model and its rule, at `path`.
  static void MakeBaseline(const std::string& path) {
    auto file = ReadLibraryFile(AUGUR_FUZZ_CORPUS "/library_import/small-with-rule.txtpb");
    ASSERT_TRUE(file.ok()) << file.status().message();
    auto library = Library::Open(path, /*create=*/true);
    ASSERT_TRUE(library.ok()) << library.status().message();
    ASSERT_TRUE(library->Import(*file, ImportMode::kAddOnly).ok());
  }
  // What the library holds, in the deterministic binary form.
  static std::string Content(Library& library) {
    auto file = library.Export();
    return file.ok() ? SerializeLibraryFile(*file, FileFormat::kBinary) : "export failed: " + file.status().message();
  }
};

// Whether a refusal says what it refuses: the input's own name (a parse error), or the
// model, rule or format version an import found wrong.
bool NamesWhatIsWrong(const std::string& message, const std::string& origin) {
  for (const std::string& what :
       {origin + ":", std::string("model '"), std::string("rule '"), std::string("format version")})
    if (message.find(what) != std::string::npos) return true;
  return false;
}

TEST_F(LibraryImportFuzz, EveryInputIsImportedAndSoundOrRefusedNamingWhatIsWrongWithTheLibraryUnchanged) {
  MakeBaseline(Path("baseline.db"));
  const std::string path = Path("library.db");
  std::filesystem::copy_file(Path("baseline.db"), path);
  auto library = std::make_unique<Library>(std::move(Library::Open(path, false)).value());
  const std::string before = Content(*library);
  int imported = 0, refused = 0;

  const auto outcome =
      augur::testing::SeededFuzz({.name = "library-import", .seed = 20260101, .max_inputs = 3000, .max_seconds = 3})
          .Run(augur::testing::LoadCorpus(AUGUR_FUZZ_CORPUS "/library_import"),
               [&](const augur::testing::FuzzInput& input) -> std::optional<std::string> {
                 auto file = ParseLibraryFile(input.bytes, FormatForPath(input.name), input.name);
                 const Status status = file.ok() ? library->Import(*file, ImportMode::kReplace) : file.status();
                 if (!status.ok()) {
                   ++refused;
                   if (!NamesWhatIsWrong(status.message(), input.name))
                     return "refused without naming what: " + status.message();
                   if (Content(*library) != before) return "a refused import changed the library: " + status.message();
                   return std::nullopt;
                 }
                 ++imported;
                 auto report = library->Verify();
                 if (!report.ok()) return "imported, then verify failed: " + report.status().message();
                 if (!report->problems.empty()) return "imported, then verify found: " + report->problems.front();
                 library.reset();  // the baseline again for the next input
                 std::filesystem::copy_file(Path("baseline.db"), path,
                                            std::filesystem::copy_options::overwrite_existing);
                 library = std::make_unique<Library>(std::move(Library::Open(path, false)).value());
                 return std::nullopt;
               });
  EXPECT_FALSE(outcome.failure) << *outcome.failure;
  if (!augur::testing::OneFuzzInput()) {
    EXPECT_GE(imported, 3) << "the corpus's valid files";
    EXPECT_GE(refused, 7) << "the corpus's malformed files";
  }
  std::cout << "[   INFO   ] " << outcome.inputs << " inputs: " << imported << " imported, " << refused << " refused\n";
}

}  // namespace
}  // namespace augur::library
