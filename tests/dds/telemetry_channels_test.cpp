// The one list of the Telemetry channels (augur/telemetry_channels.h) against the type
// idlc generates from augur.idl. The member tables are made from the list, so a channel
// the IDL lacks does not compile; what is left to check is the other way round, read
// from the generated serializer's instructions (augur_wire_Telemetry_desc.m_ops): the
// type holds the aircraft's key and then exactly the listed channels, doubles, at the
// places of the table's members and in its order.
#include "augur/telemetry_channels.h"

#include <dds/dds.h>
#include <dds/ddsc/dds_opcodes.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "augur.h"
#include "augur/wire_columns.h"

namespace augur::wire {
namespace {

// One member of the generated type as its serializer sees it.
struct GeneratedMember {
  std::uint32_t type;    // DDS_OP_VAL_4BY, DDS_OP_VAL_8BY, ...
  bool floating;         // DDS_OP_FLAG_FP
  bool key;              // DDS_OP_FLAG_KEY
  std::uint32_t offset;  // offsetof in augur_wire_Telemetry
};

// The members of augur_wire_Telemetry in the IDL's order. Each is one ADR instruction of
// two words (the op, the offset) as long as the type is flat; anything else ends the
// list with a member of type 0, which the tests below refuse.
std::vector<GeneratedMember> GeneratedMembers() {
  std::vector<GeneratedMember> members;
  const std::uint32_t* ops = augur_wire_Telemetry_desc.m_ops;
  for (std::size_t i = 0; DDS_OP(ops[i]) != DDS_OP_RTS; i += 2) {
    const std::uint32_t op = ops[i];
    const auto type = static_cast<std::uint32_t>(DDS_OP_TYPE(op));
    const bool flat = DDS_OP(op) == DDS_OP_ADR && (type == DDS_OP_VAL_4BY || type == DDS_OP_VAL_8BY);
    if (!flat) {
      members.push_back({0, false, false, 0});
      break;
    }
    members.push_back({type, (op & DDS_OP_FLAG_FP) != 0, (op & DDS_OP_FLAG_KEY) != 0, ops[i + 1]});
  }
  return members;
}

std::uint32_t OffsetOf(double augur_wire_Telemetry::*member) {
  const augur_wire_Telemetry sample{};
  return static_cast<std::uint32_t>(reinterpret_cast<const char*>(&(sample.*member)) -
                                    reinterpret_cast<const char*>(&sample));
}

TEST(TelemetryChannels, TheGeneratedTypeIsTheKeyThenTheListedChannelsInTheirOrder) {
  const std::vector<GeneratedMember> members = GeneratedMembers();
  ASSERT_EQ(members.size(), 1 + kTelemetryChannels.size()) << "aircraft_id, then t_s (time_s) and 15 channels";
  EXPECT_TRUE(members[0].key);
  EXPECT_EQ(members[0].type, static_cast<std::uint32_t>(DDS_OP_VAL_4BY)) << "aircraft_id, an int32";
  EXPECT_EQ(members[0].offset, offsetof(augur_wire_Telemetry, aircraft_id));
  for (std::size_t k = 0; k < kRecordingColumns.size(); ++k) {
    const GeneratedMember& m = members[k + 1];
    EXPECT_EQ(m.type, static_cast<std::uint32_t>(DDS_OP_VAL_8BY)) << kRecordingColumns[k].name;
    EXPECT_TRUE(m.floating) << kRecordingColumns[k].name << " is a double";
    EXPECT_FALSE(m.key) << kRecordingColumns[k].name;
    EXPECT_EQ(m.offset, OffsetOf(kRecordingColumns[k].member))
        << kRecordingColumns[k].name << " is the IDL's member " << k + 1 << " after the key";
  }
}

TEST(TelemetryChannels, TheGeneratedTypeHoldsNothingBeyondThem) {
  EXPECT_EQ(augur_wire_Telemetry_desc.m_size, sizeof(augur_wire_Telemetry));
  EXPECT_EQ(augur_wire_Telemetry_desc.m_nkeys, 1u);
  EXPECT_EQ(sizeof(augur_wire_Telemetry),
            offsetof(augur_wire_Telemetry, time_s) + kTelemetryChannels.size() * sizeof(double))
      << "the key, its padding, then the 16 doubles";
}

TEST(TelemetryChannels, TheWireColumnsAreTheListsNamesAndKinds) {
  ASSERT_EQ(kRecordingColumns.size(), kTelemetryChannels.size());
  for (std::size_t k = 0; k < kTelemetryChannels.size(); ++k)
    EXPECT_EQ(kRecordingColumns[k].name, kTelemetryChannels[k].name);
  EXPECT_EQ(kRecordingColumns[0].member, &augur_wire_Telemetry::time_s);
  EXPECT_EQ(kTelemetryChannels[0].kind, TelemetryChannelKind::kTime);
  EXPECT_EQ(FindTelemetryChannel("pde")->kind, TelemetryChannelKind::kLevels);
  EXPECT_EQ(FindTelemetryChannel("lift_lbf")->unit, "lbf");
  EXPECT_EQ(FindTelemetryChannel("pitch_rate_rad_s")->unit, "rad/s");
  EXPECT_EQ(FindTelemetryChannel("time_s"), nullptr) << "the wire's name of the time is not a channel's";
}

}  // namespace
}  // namespace augur::wire
