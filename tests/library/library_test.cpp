// The library against real SQLite files in a temporary folder.
#include "augur/library/library.h"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "augur/library/exchange.h"
#include "augur/library/model_validation.h"
#include "behind_the_back.h"
#include "model_rows.h"
#include "process.h"
#include "schema.h"
#include "thesis_models.h"

namespace augur::library {
namespace {

using google::protobuf::util::MessageDifferencer;
using testing::FullyFilledB4;
using testing::Sql;
using testing::ThesisB4;
using testing::ThesisB747;
using testing::WithoutCounts;

using augur::testing::ReadFile;

v1::Rule TryFirstRule(const std::string& name, const std::string& model) {
  v1::Rule rule;
  rule.set_name(name);
  rule.mutable_target()->set_model(model);
  rule.mutable_effect()->set_try_first(true);
  return rule;
}

class LibraryTest : public augur::testing::TempDirTest {
 protected:
  Library OpenNew(const std::string& name = "library.db") {
    auto library = Library::Open(Path(name), /*create=*/true);
    EXPECT_TRUE(library.ok()) << library.status().message();
    return std::move(library).value();
  }

  std::string ExportBytes(Library& library) {
    auto file = library.Export();
    EXPECT_TRUE(file.ok()) << file.status().message();
    return SerializeLibraryFile(*file, FileFormat::kBinary);
  }
};

TEST_F(LibraryTest, NewFileIsAtTheCurrentSchemaVersionInWalMode) {
  Library library = OpenNew();
  auto db = sqlite::Database::Open(Path("library.db"), sqlite::OpenMode::kReadOnly);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(*db->QueryInt("PRAGMA user_version"), schema::kCurrentVersion);
  auto mode = db->Prepare("PRAGMA journal_mode");
  ASSERT_TRUE(mode.ok());
  ASSERT_TRUE(*mode->Step());
  EXPECT_EQ(mode->Text(0), "wal");
}

TEST_F(LibraryTest, EveryFieldOfAModelComesBackAsStored) {
  Library library = OpenNew();
  const v1::Model model = Canonical(FullyFilledB4());
  ASSERT_TRUE(library.Add(model).ok()) << library.Add(model).message();
  auto back = library.Get("B4");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(MessageDifferencer::Equals(*back, model)) << back->DebugString();
  // Doubles survive bit for bit: 0.1/3 has no short decimal form.
  EXPECT_EQ(back->masks(0).mask().entropy_hm(), 0.1 / 3.0);
}

TEST_F(LibraryTest, ExportAndImportRoundTripBitExactInBinaryAndText) {
  Library library = OpenNew();
  ASSERT_TRUE(library.Add(FullyFilledB4()).ok());
  ASSERT_TRUE(library.Add(ThesisB747()).ok());
  ASSERT_TRUE(library.AddRule(TryFirstRule("slow-first", "B747")).ok());
  const std::string exported = ExportBytes(library);
  for (const char* name : {"library.binpb", "library.txtpb"}) {
    auto file = library.Export();
    ASSERT_TRUE(WriteLibraryFile(Path(name), *file).ok());
    Library other = OpenNew(std::string(name) + ".db");
    auto read = ReadLibraryFile(Path(name));
    ASSERT_TRUE(read.ok()) << read.status().message();
    ASSERT_TRUE(other.Import(*read, ImportMode::kAddOnly).ok());
    EXPECT_TRUE(ExportBytes(other) == exported) << name;
  }
}

TEST_F(LibraryTest, VersionOneFileIsMigratedWithItsModels) {
  {
    auto db = sqlite::Database::Open(Path("old.db"), sqlite::OpenMode::kReadWriteCreate);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(schema::MigrateTo(*db, 1).ok());
    ASSERT_TRUE(rows::InsertModel(*db, Canonical(WithoutCounts(ThesisB4()))).ok());  // no v2 data
    EXPECT_EQ(*db->QueryInt("PRAGMA user_version"), 1);
  }
  auto library = Library::Open(Path("old.db"), false);
  ASSERT_TRUE(library.ok()) << library.status().message();
  auto db = sqlite::Database::Open(Path("old.db"), sqlite::OpenMode::kReadOnly);
  EXPECT_EQ(*db->QueryInt("PRAGMA user_version"), schema::kCurrentVersion);
  auto b4 = library->Get("B4");
  ASSERT_TRUE(b4.ok()) << b4.status().message();
  EXPECT_TRUE(MessageDifferencer::Equals(*b4, Canonical(WithoutCounts(ThesisB4()))));
  EXPECT_NE(library->Verify()->problems.at(0).find("model 'B4': variables[0] 'pde': normal_level_counts are missing"),
            std::string::npos)
      << "a model from before schema 2 cannot be consulted: verify says so";
  // The version 2, 3 and 4 tables take training data now.
  ASSERT_TRUE(library
                  ->Import(
                      [] {
                        v1::LibraryFile f;
                        f.set_format_version(1);
                        *f.add_models() = FullyFilledB4();
                        return f;
                      }(),
                      ImportMode::kReplace)
                  .ok());
}

TEST_F(LibraryTest, FileFromANewerAugurIsRefusedUntouched) {
  { Library library = OpenNew(); }
  Sql(Path("library.db"), "PRAGMA user_version = 99");
  const std::string before = ReadFile(Path("library.db"));
  auto library = Library::Open(Path("library.db"), false);
  ASSERT_FALSE(library.ok());
  EXPECT_EQ(library.status().code(), ErrorCode::kFailedPrecondition);
  EXPECT_NE(library.status().message().find("schema version 99, newer"), std::string::npos);
  EXPECT_TRUE(ReadFile(Path("library.db")) == before) << "the file changed";
}

TEST_F(LibraryTest, CorruptFileIsRefusedUntouched) {
  std::ofstream(Path("corrupt.db"), std::ios::binary) << std::string(8192, '\x5a');
  const std::string before = ReadFile(Path("corrupt.db"));
  auto library = Library::Open(Path("corrupt.db"), false);
  ASSERT_FALSE(library.ok());
  EXPECT_EQ(library.status().code(), ErrorCode::kDataLoss);
  EXPECT_NE(library.status().message().find("not an Augur library"), std::string::npos);
  EXPECT_TRUE(ReadFile(Path("corrupt.db")) == before) << "the file changed";
}

TEST_F(LibraryTest, ForeignSqliteDatabaseIsRefusedUntouched) {
  Sql(Path("other.db"), "CREATE TABLE accounts (id INTEGER)");
  const std::string before = ReadFile(Path("other.db"));
  auto library = Library::Open(Path("other.db"), false);
  ASSERT_FALSE(library.ok());
  EXPECT_NE(library.status().message().find("not an Augur library"), std::string::npos);
  EXPECT_TRUE(ReadFile(Path("other.db")) == before) << "the file changed";
}

TEST_F(LibraryTest, VerifyFindsMasksDamagedByHand) {
  {
    Library library = OpenNew();
    ASSERT_TRUE(library.Add(ThesisB4()).ok());
    ASSERT_TRUE(library.Add(ThesisB747()).ok());
    auto report = library.Verify();
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->problems.empty()) << report->problems.front();
    EXPECT_EQ(report->models_checked, 2);
  }
  // A second output in mb4_l, and a row missing from mb747_v.
  Sql(Path("library.db"),
      "UPDATE mask SET cells = '-1 0 0 0 -2; -3 -4 0 0 0; 0 0 1 1 0' WHERE output = 'l' AND "
      "model_id = (SELECT id FROM model WHERE name = 'B4')");
  Sql(Path("library.db"),
      "UPDATE mask SET cells = '0 0 0 0 0; -1 -2 0 0 -3' WHERE output = 'v' AND "
      "model_id = (SELECT id FROM model WHERE name = 'B747')");
  auto library = Library::Open(Path("library.db"), false);
  auto report = library->Verify();
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->problems.size(), 2u);
  EXPECT_NE(report->problems[0].find("model 'B4': masks[0] 'l'"), std::string::npos) << report->problems[0];
  EXPECT_NE(report->problems[1].find("model 'B747'"), std::string::npos) << report->problems[1];
  EXPECT_NE(report->problems[1].find("mask has 2 rows"), std::string::npos) << report->problems[1];
}

TEST_F(LibraryTest, VerifyReportsAVariableDeletedByHandInsteadOfCrashing) {
  {
    Library library = OpenNew();
    ASSERT_TRUE(library.Add(FullyFilledB4()).ok());
  }
  Sql(Path("library.db"), "PRAGMA foreign_keys=ON; DELETE FROM variable WHERE name = 'l'");
  auto library = Library::Open(Path("library.db"), false);
  auto report = library->Verify();
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->problems.size(), 1u);
  EXPECT_NE(report->problems[0].find("model 'B4': variable positions are not 0..2 (found 3)"), std::string::npos)
      << report->problems[0];
  EXPECT_EQ(library->Get("B4").status().code(), ErrorCode::kDataLoss);
}

struct Malformed {
  std::string what;
  std::function<void(v1::LibraryFile&)> damage;
  std::string message;  // the item and field the error must name
};

TEST_F(LibraryTest, MalformedImportsAreRejectedByNameAndChangeNothing) {
  Library library = OpenNew();
  ASSERT_TRUE(library.Add(ThesisB4()).ok());
  ASSERT_TRUE(library.AddRule(TryFirstRule("b4-first", "B4")).ok());
  const std::string before = ExportBytes(library);
  const Malformed cases[] = {
      {"missing field", [](auto& f) { f.mutable_models(0)->mutable_variables(2)->clear_telemetry_field(); },
       "model 'B747': variables[2] 'l': telemetry_field is empty"},
      {"missing interval", [](auto& f) { f.mutable_models(0)->clear_sampling_interval_s(); },
       "model 'B747': sampling_interval_s must be 0.1..60 s, the intervals the monitor runs; got 0"},
      {"mask of the wrong shape",
       [](auto& f) { f.mutable_models(0)->mutable_masks(1)->mutable_mask()->mutable_mask()->set_rows(2); },
       "model 'B747': masks[1] 'v'.mask: cells must hold rows x columns = 10 values, got 15"},
      {"landmarks not increasing",
       [](auto& f) { f.mutable_models(0)->mutable_variables(4)->set_inner_landmarks(1, -0.01); },
       "model 'B747': variables[4] 'ga'"},
      {"duplicate name", [](auto& f) { f.mutable_models(0)->set_name("B4"); }, "model 'B4' is already in the library"},
      {"rule naming a missing model", [](auto& f) { *f.add_rules() = TryFirstRule("x", "B13"); },
       "rule 'x': target: names the model 'B13', which is not in the library"},
      {"output without a mask", [](auto& f) { f.mutable_models(0)->mutable_masks()->RemoveLast(); },
       "model 'B747': masks: output 'ga' has no mask"},
      {"normal counts of the wrong shape",
       [](auto& f) { f.mutable_models(0)->mutable_masks(0)->mutable_normal_counts(0)->clear_input_levels(); },
       "model 'B747': masks[0] 'l'.normal_counts[0]: input_levels must hold one level per mask input (3), got 0"},
      {"excitation of no size",
       [](auto& f) { f.mutable_models(0)->add_excitation()->set_telemetry_field("elevator_trim_rad"); },
       "model 'B747': excitation[0] 'elevator_trim_rad': rms_deviation must be positive and finite"},
      {"excitation twice",
       [](auto& f) {
         for (int i = 0; i < 2; ++i) {
           auto* e = f.mutable_models(0)->add_excitation();
           e->set_telemetry_field("thrust_trim_lbf");
           e->set_rms_deviation(2400);
         }
       },
       "model 'B747': excitation[1] 'thrust_trim_lbf': excitation must be sorted by telemetry_field, each field once"},
  };
  for (const auto& c : cases) {
    v1::LibraryFile file;
    file.set_format_version(1);
    *file.add_models() = ThesisB747();
    c.damage(file);
    const Status status = library.Import(file, ImportMode::kAddOnly);
    ASSERT_FALSE(status.ok()) << c.what;
    EXPECT_NE(status.message().find(c.message), std::string::npos) << c.what << ": " << status.message();
    EXPECT_TRUE(ExportBytes(library) == before) << c.what;
  }
}

TEST_F(LibraryTest, TextFilesWithUnknownFieldsAreRejectedWithTheirLine) {
  const std::string text = "format_version: 1\nmodels {\n  name: \"B4\"\n  nmae: \"x\"\n}\n";
  auto file = ParseLibraryFile(text, FileFormat::kText, "edit.txtpb");
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.status().message().find("edit.txtpb:4:"), std::string::npos) << file.status().message();
  EXPECT_NE(file.status().message().find("nmae"), std::string::npos);
}

TEST_F(LibraryTest, UntrustedBinaryFilesAreBoundedInSizeAndNesting) {
  EXPECT_FALSE(ParseLibraryFile(std::string("\xff\xff\xff", 3), FileFormat::kBinary, "x").ok());
  EXPECT_FALSE(ParseLibraryFile(std::string(kMaxExchangeFileBytes + 1, '\0'), FileFormat::kBinary, "x").ok());
  // Fifty nested groups of an unknown field after a valid format_version: protobuf's
  // default nesting limit (100) accepts the bytes, the exchange format's (16) does not.
  std::string deep = "\x08\x01";
  for (int i = 0; i < 50; ++i) deep += '\x7b';  // field 15, start group
  for (int i = 0; i < 50; ++i) deep += '\x7c';  // field 15, end group
  v1::LibraryFile unlimited;
  ASSERT_TRUE(unlimited.ParseFromString(deep));
  auto limited = ParseLibraryFile(deep, FileFormat::kBinary, "deep");
  EXPECT_FALSE(limited.ok());
  auto no_version = ParseLibraryFile("", FileFormat::kBinary, "empty");
  ASSERT_FALSE(no_version.ok());
  EXPECT_NE(no_version.status().message().find("format_version is missing"), std::string::npos);
}

TEST_F(LibraryTest, ModelNamedByARuleCannotBeRemoved) {
  Library library = OpenNew();
  ASSERT_TRUE(library.Add(ThesisB4()).ok());
  ASSERT_TRUE(library.AddRule(TryFirstRule("b4-first", "B4")).ok());
  const Status status = library.Remove("B4");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("rule 'b4-first'"), std::string::npos);
  ASSERT_TRUE(library.RemoveRule("b4-first").ok());
  EXPECT_TRUE(library.Remove("B4").ok());
  EXPECT_EQ(library.Get("B4").status().code(), ErrorCode::kNotFound);
}

TEST_F(LibraryTest, EnableDisableAndPriorityAreStored) {
  Library library = OpenNew();
  ASSERT_TRUE(library.Add(ThesisB4()).ok());
  ASSERT_TRUE(library.SetEnabled("B4", false).ok());
  ASSERT_TRUE(library.SetPriority("B4", 7).ok());
  auto b4 = library.Get("B4");
  EXPECT_FALSE(b4->enabled());
  EXPECT_EQ(b4->priority(), 7);
  EXPECT_EQ(library.SetEnabled("B99", true).code(), ErrorCode::kNotFound);
}

TEST_F(LibraryTest, AReaderSeesAnotherConnectionsCommitThroughDataVersion) {
  Library reader = OpenNew();
  auto writer = Library::Open(Path("library.db"), false);
  const auto before = *reader.DataVersion();
  EXPECT_EQ(*reader.DataVersion(), before);  // nothing happened
  ASSERT_TRUE(writer->Add(ThesisB4()).ok());
  EXPECT_NE(*reader.DataVersion(), before);
  EXPECT_TRUE(reader.Get("B4").ok());
}

TEST_F(LibraryTest, TwoProcessesNeverSeeAHalfWrittenModel) {
  { Library library = OpenNew(); }
  const v1::Model model = Canonical(FullyFilledB4());
  const pid_t writer = fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {  // the writer: imports and removes the model over and over
    auto library = Library::Open(Path("library.db"), false);
    v1::LibraryFile file;
    file.set_format_version(1);
    *file.add_models() = model;
    bool ok = library.ok();
    for (int i = 0; ok && i < 150; ++i)
      ok = library->Import(file, ImportMode::kReplace).ok() && (i % 3 != 0 || library->Remove("B4").ok());
    _exit(ok ? 0 : 1);
  }
  auto reader = Library::Open(Path("library.db"), false);
  ASSERT_TRUE(reader.ok());
  int complete = 0, absent = 0;
  for (int status = 0; waitpid(writer, &status, WNOHANG) == 0;) {
    auto seen = reader->Get("B4");
    if (seen.ok()) {
      ASSERT_TRUE(MessageDifferencer::Equals(*seen, model)) << "a partial model was read";
      ++complete;
    } else {
      ASSERT_EQ(seen.status().code(), ErrorCode::kNotFound) << seen.status().message();
      ++absent;
    }
  }
  int status = 0;
  waitpid(writer, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_GT(complete + absent, 10);  // the reader really read while the writer wrote
}

TEST(ModelValidation, ThesisModelsBecomeGenerativeModels) {
  auto b4 = ToGenerativeModel(ThesisB4());
  ASSERT_TRUE(b4.ok()) << b4.status().message();
  EXPECT_EQ(b4->sampling_interval_s(), 6.0);  // sintb4
  ASSERT_EQ(b4->masks().size(), 3u);
  EXPECT_EQ(b4->masks()[0].complexity(), 5);  // mb4_l: four inputs and the output
  EXPECT_FALSE(b4->recoding(0).has_value());  // pde holds its levels
  ASSERT_TRUE(b4->recoding(2).has_value());
  EXPECT_EQ(b4->recoding(2)->inner_landmarks()[0], -0.1101e4);  // fb4_l
  EXPECT_TRUE(ToGenerativeModel(ThesisB747()).ok());
}

}  // namespace
}  // namespace augur::library
