// augur-plant publish as the service meets it: the real binary runs as a separate
// process (tests/support/child_process.h) and this test reads its Telemetry in-process
// with the shared QoS (augur/wire_qos.h). A published flight arrives complete, in order,
// with every channel equal to the row `augur-plant simulate` writes for the same
// scenario; the publisher waits for its first reader; a flight longer than the writer's
// history arrives complete at full speed; --speed paces on the clock; a partition keeps
// the flight from readers elsewhere; SIGINT / SIGTERM end a flight cleanly; a fleet on
// one writer arrives complete, each aircraft equal to its own simulation.
//
// Like wire_test.cpp, each test runs on the loopback-only configuration in a domain id
// derived from the process id (offset from wire_test's, so the two executables' tests
// that ctest runs side by side rarely share one) and waits on waitsets, never sleeps.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "augur.h"
#include "augur/recording.h"
#include "augur/wire_columns.h"
#include "augur/wire_qos.h"
#include "child_process.h"
#include "process.h"
#include "test_domain.h"

namespace {

using augur::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

constexpr auto kPatience = std::chrono::seconds(20);  // the waits end as soon as the data are in

using augur::testing::TestDomain;

struct Received {
  augur_wire_Telemetry sample;
  dds_time_t written_at;  // the publisher's source timestamp (its wall clock at dds_write)
};

// The samples' times, for messages and order checks.
std::vector<double> Times(const std::vector<Received>& received) {
  std::vector<double> times;
  for (const auto& r : received) times.push_back(r.sample.time_s);
  return times;
}
std::vector<double> Instants(int first, int last) {
  std::vector<double> times;
  for (int t = first; t <= last; ++t) times.push_back(t);
  return times;
}

// The summary line's sample count, if the output has one.
std::optional<long> SummarySamples(const std::string& output) {
  static const std::regex summary(R"(augur-plant publish: aircraft -?\d+, (\d+) samples)");
  std::smatch match;
  if (!std::regex_search(output, match, summary)) return std::nullopt;
  return std::stol(match[1].str());
}

class PublisherTest : public augur::testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG, 1);
    participant_ = dds_create_participant(TestDomain(), nullptr, nullptr);
    ASSERT_GT(participant_, 0) << dds_strretcode(participant_);
    dds_qos_t* qos = augur_wire_telemetry_qos();
    topic_ = dds_create_topic(participant_, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, qos, nullptr);
    dds_delete_qos(qos);
    ASSERT_GT(topic_, 0) << dds_strretcode(topic_);
  }
  void TearDown() override {
    if (participant_ > 0) dds_delete(participant_);
    TempDirTest::TearDown();
  }

  // A Telemetry reader with the service's QoS in `partition` (nullptr: the default).
  // `keep_all` makes its own history unbounded (history is not matched against the
  // writer's), so whatever the writer delivers stays until taken: a missing sample is
  // then the writer's doing, not this reader's.
  dds_entity_t Reader(const char* partition = nullptr, bool keep_all = false) {
    dds_qos_t* subscriber_qos = dds_create_qos();
    if (partition != nullptr) dds_qset_partition1(subscriber_qos, partition);
    const dds_entity_t subscriber = dds_create_subscriber(participant_, subscriber_qos, nullptr);
    dds_delete_qos(subscriber_qos);
    EXPECT_GT(subscriber, 0) << dds_strretcode(subscriber);
    dds_qos_t* qos = augur_wire_telemetry_qos();
    if (keep_all) dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    const dds_entity_t reader = dds_create_reader(subscriber, topic_, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader, 0) << dds_strretcode(reader);
    return reader;
  }

  ChildProcess Publish(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), {"publish", "--domain", std::to_string(TestDomain())});
    return ChildProcess(AUGUR_PLANT_BIN, arguments, {{"CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG}},
                        Path("publisher.log"));
  }

  // Takes samples with data as they arrive until `wanted` came or kPatience passed.
  std::vector<Received> TakeUntil(dds_entity_t reader, std::size_t wanted) {
    std::vector<Received> received;
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
    const dds_entity_t waitset = dds_create_waitset(participant_);
    dds_waitset_attach(waitset, condition, 0);
    const dds_time_t deadline = dds_time() + DDS_SECS(std::chrono::seconds(kPatience).count());
    constexpr std::size_t kBatch = 64;
    while (received.size() < wanted) {
      void* buffer[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(reader, buffer, infos, kBatch, kBatch);
      EXPECT_GE(n, 0) << dds_strretcode(n);
      if (n < 0) break;
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data)
          received.push_back({*static_cast<const augur_wire_Telemetry*>(buffer[i]), infos[i].source_timestamp});
      if (n > 0) {
        dds_return_loan(reader, buffer, n);
        continue;
      }
      if (dds_time() >= deadline) break;
      dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    }
    dds_delete(waitset);
    dds_delete(condition);
    return received;
  }

  // The recording `augur-plant simulate` writes for the scenario.
  augur::Result<augur::RecordingTable> Simulated(const std::string& scenario) {
    const std::string csv = Path("simulated.csv");
    const auto run = augur::testing::RunTool(AUGUR_PLANT_BIN, "simulate " + scenario + " --output " + csv);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return augur::ReadCsvFile(csv);
  }

  dds_entity_t participant_ = 0;
  dds_entity_t topic_ = 0;
};

std::vector<std::string> Split(const std::string& words) {
  std::vector<std::string> out;
  std::istringstream in(words);
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

TEST_F(PublisherTest, FlightArrivesCompleteInOrderWithTheSimulatedValues) {
  // A shaken B4 (INPT 2: the perturbation levels change), 61 instants: within the
  // reader's KEEP_LAST 64, so the service's QoS keeps them all until taken.
  const std::string scenario = "--inpt 2 --tmx 60 --cint 1 --seed 7";
  const auto simulated = Simulated(scenario);
  ASSERT_TRUE(simulated.ok()) << simulated.status().message();
  const augur::RecordingTable& expected = *simulated;
  ASSERT_EQ(expected.rows(), 61u);
  const dds_entity_t reader = Reader();
  ChildProcess publisher = Publish(Split(scenario + " --aircraft-id 7"));

  const std::vector<Received> received = TakeUntil(reader, expected.rows());
  ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
  ASSERT_EQ(received.size(), expected.rows()) << publisher.Output();
  for (std::size_t row = 0; row < expected.rows(); ++row) {
    const augur_wire_Telemetry& got = received[row].sample;
    EXPECT_EQ(got.aircraft_id, 7);
    for (const auto& channel : augur::wire::kRecordingColumns)
      EXPECT_EQ(got.*channel.member, (*expected.Column(channel.name))[row])
          << channel.name << " at row " << row << " (t = " << got.time_s << " s)";
  }
  EXPECT_NE(publisher.Output().find("augur-plant publish: aircraft 7, 61 samples, 0..60 s, domain " +
                                    std::to_string(TestDomain()) + "\n"),
            std::string::npos)
      << publisher.Output();
}

TEST_F(PublisherTest, PublisherWaitsForItsFirstReaderBeforeTheFirstSample) {
  // Watch the publisher's writer appear in the discovery data, and only then create the
  // reader: had the publisher not waited, t = 0 would be gone (VOLATILE).
  const dds_entity_t publications =
      dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  ASSERT_GT(publications, 0) << dds_strretcode(publications);
  ChildProcess publisher = Publish(Split("--tmx 30 --cint 1"));
  bool writer_seen = false;
  {
    const dds_entity_t condition = dds_create_readcondition(publications, DDS_ANY_STATE);
    const dds_entity_t waitset = dds_create_waitset(participant_);
    dds_waitset_attach(waitset, condition, 0);
    const dds_time_t deadline = dds_time() + DDS_SECS(std::chrono::seconds(kPatience).count());
    while (!writer_seen && dds_time() < deadline) {
      void* buffer[1] = {nullptr};
      dds_sample_info_t info;
      const dds_return_t n = dds_take(publications, buffer, &info, 1, 1);
      ASSERT_GE(n, 0) << dds_strretcode(n);
      if (n == 0) {
        dds_waitset_wait_until(waitset, nullptr, 0, deadline);
        continue;
      }
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(buffer[0]);
      writer_seen = info.valid_data && std::string(endpoint->topic_name) == AUGUR_WIRE_TELEMETRY_TOPIC;
      dds_return_loan(publications, buffer, n);
    }
    dds_delete(waitset);
    dds_delete(condition);
  }
  ASSERT_TRUE(writer_seen) << publisher.Output();
  EXPECT_FALSE(publisher.Wait(std::chrono::milliseconds(0))) << "it waits for a reader: " << publisher.Output();

  const dds_entity_t reader = Reader();
  const std::vector<Received> received = TakeUntil(reader, 31);
  EXPECT_EQ(Times(received), Instants(0, 30)) << publisher.Output();
  EXPECT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
}

TEST_F(PublisherTest, FlightLongerThanTheWriterHistoryArrivesCompleteAtFullSpeed) {
  // 601 samples, 9 times the writer's KEEP_LAST 64: without waiting for
  // acknowledgements the writer would push out samples a reader has not acknowledged
  // yet (one that discovered the writer late asks for them again and gets a gap).
  const dds_entity_t reader = Reader(nullptr, /*keep_all=*/true);
  ChildProcess publisher = Publish(Split("--inpt 4 --tmx 600 --cint 1 --speed max"));
  const std::vector<Received> received = TakeUntil(reader, 601);
  ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
  EXPECT_EQ(Times(received), Instants(0, 600));
  EXPECT_EQ(SummarySamples(publisher.Output()), 601) << publisher.Output();
}

TEST_F(PublisherTest, SpeedPacesTheSamplesOnTheClock) {
  // 20 samples 1 s apart at 10x real time: 1.9 s from the first write to the last, by
  // the publisher's own timestamps. A lower bound only: a busy machine may be slower.
  constexpr double kSpeed = 10.0;
  const dds_entity_t reader = Reader();
  ChildProcess publisher = Publish(Split("--tmx 19 --cint 1 --speed 10"));
  const std::vector<Received> received = TakeUntil(reader, 20);
  ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
  ASSERT_EQ(received.size(), 20u) << publisher.Output();
  const double spread_s = static_cast<double>(received.back().written_at - received.front().written_at) * 1e-9;
  EXPECT_GE(spread_s, (20 - 1) / kSpeed * 0.9);
}

TEST_F(PublisherTest, PartitionKeepsTheFlightFromReadersElsewhere) {
  const dds_entity_t fleet = Reader("fleet");
  const dds_entity_t elsewhere = Reader();  // the default partition
  ChildProcess publisher = Publish(Split("--tmx 10 --cint 1 --partition fleet"));
  EXPECT_EQ(Times(TakeUntil(fleet, 11)), Instants(0, 10));
  // Once the publisher exits, its matched readers acknowledged everything (the linger).
  ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
  void* buffer[1] = {nullptr};
  dds_sample_info_t info;
  EXPECT_EQ(dds_take(elsewhere, buffer, &info, 1, 1), 0);
}

TEST_F(PublisherTest, NoReaderWithinTheWaitIsAFailureNamingDomainAndPartition) {
  const dds_entity_t reader = Reader();  // in the default partition, not in "fleet"
  ChildProcess publisher = Publish(Split("--tmx 10 --partition fleet --wait-for-service 0.5"));
  EXPECT_EQ(publisher.Wait(kPatience), 1);
  EXPECT_NE(publisher.Output().find("no subscriber matched on domain " + std::to_string(TestDomain()) +
                                    " partition 'fleet' within 0.5 s"),
            std::string::npos)
      << publisher.Output();
  void* buffer[1] = {nullptr};
  dds_sample_info_t info;
  EXPECT_EQ(dds_take(reader, buffer, &info, 1, 1), 0);
}

TEST_F(PublisherTest, SigintAndSigtermEndTheFlightCleanlyAfterTheLinger) {
  for (const int signal : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal == SIGINT ? "SIGINT" : "SIGTERM");
    const dds_entity_t reader = Reader(nullptr, /*keep_all=*/true);
    // A flight of 10000 s at 20 samples per second: the signal ends it.
    ChildProcess publisher = Publish(Split("--tmx 10000 --cint 1 --speed 20"));
    std::vector<Received> received = TakeUntil(reader, 5);
    ASSERT_EQ(received.size(), 5u) << publisher.Output();
    ASSERT_TRUE(publisher.Signal(signal));
    ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
    const std::string output = publisher.Output();
    EXPECT_NE(output.find(signal == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"), std::string::npos) << output;
    const std::optional<long> written = SummarySamples(output);
    ASSERT_TRUE(written) << output;
    // Every sample written reached the reader before the publisher let go (the linger).
    const std::vector<Received> rest = TakeUntil(reader, static_cast<std::size_t>(*written) - received.size());
    received.insert(received.end(), rest.begin(), rest.end());
    EXPECT_EQ(Times(received), Instants(0, static_cast<int>(*written) - 1)) << output;
    dds_delete(reader);
  }
}

TEST_F(PublisherTest, TwoAircraftOfAFleetArriveCompleteEachEqualToItsOwnSimulation) {
  // One writer, two aircraft: aircraft 1 (the command line's normal steps, seed 555) has
  // B747's accident at 60 s; aircraft 2 is shaken (INPT 2, seed 7) and sampled every 2 s.
  // 121 + 61 samples at full speed: past the writer's history of 64 per aircraft.
  struct Member {
    std::int32_t id;
    std::string entry, alone;  // its --fleet entry; the same flight for `augur-plant simulate`
    std::size_t samples;
  };
  const std::string shared = "--inpt 4 --tmx 120 --cint 1 --seed 555";
  const Member fleet[] = {
      {1, "1:broken=B747,tbreak=60", shared + " --broken B747 --tbreak 60", 121},
      {2, "2:inpt=2,seed=7,cint=2", "--inpt 2 --tmx 120 --cint 2 --seed 7", 61},
  };
  const dds_entity_t reader = Reader(nullptr, /*keep_all=*/true);
  ChildProcess publisher = Publish(Split(shared + " --fleet " + fleet[0].entry + " --fleet " + fleet[1].entry));
  std::vector<Received> received = TakeUntil(reader, fleet[0].samples + fleet[1].samples);
  ASSERT_EQ(publisher.Wait(kPatience), 0) << publisher.Output();
  ASSERT_EQ(received.size(), fleet[0].samples + fleet[1].samples) << publisher.Output();

  for (const Member& member : fleet) {
    SCOPED_TRACE("aircraft " + std::to_string(member.id));
    const auto simulated = Simulated(member.alone);
    ASSERT_TRUE(simulated.ok()) << simulated.status().message();
    ASSERT_EQ(simulated->rows(), member.samples);
    std::vector<augur_wire_Telemetry> own;
    for (const Received& r : received)
      if (r.sample.aircraft_id == member.id) own.push_back(r.sample);
    ASSERT_EQ(own.size(), member.samples);
    for (std::size_t row = 0; row < own.size(); ++row)
      for (const auto& channel : augur::wire::kRecordingColumns)
        ASSERT_EQ(own[row].*channel.member, (*simulated->Column(channel.name))[row])
            << channel.name << " at row " << row << " (t = " << own[row].time_s << " s)";
    EXPECT_NE(publisher.Output().find("augur-plant publish: aircraft " + std::to_string(member.id) + ", " +
                                      std::to_string(member.samples) + " samples, 0..120 s"),
              std::string::npos)
        << publisher.Output();
  }
  // In the order written (the publisher's timestamps), the sample times never go back:
  // the two flights are interleaved in sample-time order.
  std::stable_sort(received.begin(), received.end(),
                   [](const Received& a, const Received& b) { return a.written_at < b.written_at; });
  for (std::size_t i = 1; i < received.size(); ++i)
    ASSERT_LE(received[i - 1].sample.time_s, received[i].sample.time_s) << "write " << i;
}

TEST_F(PublisherTest, AFleetEntryThatCannotFlyIsRefusedNamingTheEntry) {
  struct Case {
    std::string flags, message;
  };
  const Case cases[] = {
      {"--fleet 1 --fleet 1:seed=3", "--fleet 1:seed=3: aircraft 1 is already in the fleet"},
      {"--fleet 1 --fleet 2:sed=7", "--fleet 2:sed=7: unknown scenario option 'sed' (one of aircraft, broken,"},
      {"--fleet 3:seed=x", "--fleet 3:seed=x: --seed: 'x' is not a number"},
      {"--fleet 4:broken=B9", "--fleet 4:broken=B9: --broken: "},
      {"--fleet x:seed=1", "--fleet x:seed=1: the aircraft id must be an int32"},
      {"--fleet 5:seed", "--fleet 5:seed: 'seed' is not NAME=VALUE"},
      {"--aircraft-id 1 --fleet 2", "--aircraft-id and --fleet exclude each other"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.flags);
    const auto run = augur::testing::RunTool(AUGUR_PLANT_BIN, "publish --tmx 10 --wait-for-service 0 " + c.flags);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("augur-plant: " + c.message), std::string::npos) << run.output;
  }
}

}  // namespace
