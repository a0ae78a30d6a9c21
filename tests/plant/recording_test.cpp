#include "augur/plant/recording.h"

#include <gtest/gtest.h>

#include "scenarios.h"

namespace augur::plant {
namespace {

TEST(Recording, CsvParsesBackToTheSameDoubles) {
  const auto records = testing::Fly(testing::ShakenFlight(555));
  auto table = ParseCsv(FormatCsv(records), "shaken.csv");
  ASSERT_TRUE(table.ok()) << table.status().message();
  ASSERT_EQ(table->rows(), records.size());
  const auto lift = *table->Column("lift_lbf");
  for (std::size_t i = 0; i < records.size(); ++i) ASSERT_EQ(lift[i], records[i].lift_lbf);
  EXPECT_EQ(table->names().size(), RecordColumns().size());
}

TEST(Recording, MalformedCsvNamesTheLineAndColumn) {
  const auto error = [](std::string_view text) { return ParseCsv(text, "r.csv").status().message(); };
  EXPECT_EQ(error("t_s,pde\n0,1\n6,abc\n"), "r.csv:3: column 'pde': 'abc' is not a number");
  EXPECT_EQ(error("t_s,pde\n0,1,2\n"), "r.csv:2: 3 fields, the header has 2");
  EXPECT_EQ(error("t_s,pde\n0,nan\n"), "r.csv:2: column 'pde': 'nan' is not a finite number");
  EXPECT_EQ(error("t_s,t_s\n"), "r.csv:1: column 't_s' appears twice");
  EXPECT_EQ(error(""), "r.csv: empty, no header row");
  auto table = ParseCsv("t_s,pde\r\n0,1\r\n", "crlf.csv");
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->Column("missing").status().message(), "the recording has no column 'missing' (it has t_s, pde)");
}

TEST(Recording, ARecordingWhoseStepDoesNotDivideTheIntervalIsRefused) {
  // CINT = 6 s read every 11 s would keep t = 0, 66, 132, ...: one row in eleven.
  auto table = ParseCsv("t_s,x\n0,0\n6,1\n12,2\n18,3\n60,4\n66,5\n", "coarse.csv");
  auto sampled = table->SampledEvery(11.0);
  ASSERT_FALSE(sampled.ok());
  EXPECT_NE(sampled.status().message().find("cannot be read every 11 s"), std::string::npos);
}

TEST(Recording, SamplingAFineRecordingKeepsTheInstantsOnTheGrid) {
  // Thesis 5.6: a CINT = 1 s flight read every sintb4 = 6 s.
  auto table = ParseCsv("t_s,x\n0,0\n1,1\n2,2\n3,3\n4,4\n5,5\n6,6\n7,7\n8,8\n9,9\n10,10\n11,11\n12,12\n", "fine.csv");
  auto sampled = table->SampledEvery(6.0);
  ASSERT_TRUE(sampled.ok());
  const auto x = *sampled->Column("x");
  EXPECT_EQ(std::vector<double>(x.begin(), x.end()), (std::vector<double>{0, 6, 12}));
}

}  // namespace
}  // namespace augur::plant
