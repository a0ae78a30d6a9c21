// The service's configuration (service/node/service_config.h): the defaults, the
// text-format file, the AUGUR_* environment (handed in as a map, never setenv) and the
// flags, each layer overriding the one before; validation with errors that name the
// source and the field; the monitor's settings; the printed configuration.
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "augur/service/monitor_settings.h"
#include "augur/wire_qos.h"
#include "service_config.h"
#include "service_settings.h"

namespace augur::service::node {
namespace {

using Strings = std::vector<std::string>;
using Environment = std::map<std::string, std::string>;

// A file of this test's own (ctest runs the tests in parallel processes).
std::string TempPath(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "augur_node_" + test->name() + "_" + std::to_string(::getpid()) + "_" + name;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The flags as augur-service parses them (argv without the program name).
cli::Arguments Flags(const Strings& args) {
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  auto parsed = cli::Arguments::Parse(ConfigOptions(), static_cast<int>(argv.size()), argv.data(), 0);
  EXPECT_TRUE(parsed.ok()) << parsed.status().message();
  return parsed.ok() ? std::move(parsed).value() : cli::Arguments{};
}

Strings List(const google::protobuf::RepeatedPtrField<std::string>& field) { return {field.begin(), field.end()}; }

// Every error case below has the library, so the library's own check stays out of it.
const Environment kWithLibrary = {{"AUGUR_LIBRARY", "/var/lib/augur/library.db"}};

Environment With(Environment environment, const std::string& name, const std::string& value) {
  environment[name] = value;
  return environment;
}

// The error of loading these sources (the test fails when they load).
std::string ErrorOf(const ConfigSources& sources) {
  auto config = LoadServiceConfig(sources);
  EXPECT_FALSE(config.ok()) << "loaded:\n" << (config.ok() ? FormatServiceConfig(*config) : "");
  return config.ok() ? "" : config.status().message();
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- the layers ----------------------------------------------------------------

TEST(ServiceConfig, DefaultsAreTheProtosDocumentedValues) {
  // The defaults the help texts promise.
  const ServiceConfig defaults = DefaultServiceConfig();
  EXPECT_FALSE(defaults.has_library());  // required, no default
  EXPECT_EQ(defaults.domain(), 0);
  EXPECT_TRUE(defaults.partitions().empty());  // the default partition
  EXPECT_EQ(defaults.service_id(), 1);
  EXPECT_EQ(defaults.mode(), "augur");
  EXPECT_EQ(defaults.initial_model(), "B4");
  EXPECT_EQ(defaults.stale_after_s(), 10.0);
  EXPECT_EQ(defaults.status_period_s(), 5.0);
  EXPECT_EQ(defaults.health_period_s(), 2.0);
  EXPECT_EQ(defaults.library_poll_s(), 2.0);
  EXPECT_EQ(defaults.max_aircraft(), 20000);
  EXPECT_EQ(defaults.forget_after_s(), 3600.0);
  EXPECT_EQ(defaults.max_aircraft_rate_hz(), 5000.0);
  EXPECT_TRUE(defaults.tune().empty());

  // Loaded with only the library given, every other field keeps its default.
  auto loaded = LoadServiceConfig({std::nullopt, kWithLibrary, nullptr});
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ServiceConfig expected = defaults;
  expected.set_library("/var/lib/augur/library.db");
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(*loaded, expected)) << loaded->DebugString();
}

TEST(ServiceConfig, TheDefaultMonitorIsAugurModeWatchingWithB4) {
  auto monitor = MonitorConfigFrom(DefaultServiceConfig());
  ASSERT_TRUE(monitor.ok()) << monitor.status().message();
  EXPECT_EQ(monitor->detector.mode, DecisionMode::kAugur);
  EXPECT_EQ(monitor->initial_model, "B4");
  // No knob tuned: the monitor's own defaults.
  EXPECT_EQ(monitor->detector.augur.drift_bits, MonitorConfig{}.detector.augur.drift_bits);
  EXPECT_EQ(monitor->consultation.past_rows, 200);
}

TEST(ServiceConfig, EachLayerOverridesTheOneBeforeForTheSameField) {
  // domain through all four layers: default 0, file 5, AUGUR_DOMAIN 6, --domain 7.
  const std::string file = WriteFile("augur.conf", "library: \"/srv/library.db\"\ndomain: 5\nservice_id: 3\n");
  const Environment environment = {{"AUGUR_DOMAIN", "6"}, {"AUGUR_MODE", "thesis"}};
  const cli::Arguments flags = Flags({"--domain", "7", "--stale-after-s=12.5"});

  auto file_only = LoadServiceConfig({file, {}, nullptr});
  ASSERT_TRUE(file_only.ok()) << file_only.status().message();
  EXPECT_EQ(file_only->domain(), 5);

  auto with_env = LoadServiceConfig({file, environment, nullptr});
  ASSERT_TRUE(with_env.ok()) << with_env.status().message();
  EXPECT_EQ(with_env->domain(), 6);

  auto all = LoadServiceConfig({file, environment, &flags});
  ASSERT_TRUE(all.ok()) << all.status().message();
  EXPECT_EQ(all->domain(), 7);
  // What a later layer leaves out keeps the earlier layer's value.
  EXPECT_EQ(all->library(), "/srv/library.db");  // file
  EXPECT_EQ(all->service_id(), 3);               // file
  EXPECT_EQ(all->mode(), "thesis");              // environment
  EXPECT_EQ(all->stale_after_s(), 12.5);         // flag
  EXPECT_EQ(all->initial_model(), "B4");         // default
}

TEST(ServiceConfig, ARepeatedFieldGivenInALaterLayerReplacesTheEarlierList) {
  const std::string file =
      WriteFile("augur.conf", "library: \"/srv/library.db\"\npartitions: \"north\"\npartitions: \"south\"\n");
  auto from_file = LoadServiceConfig({file, {}, nullptr});
  ASSERT_TRUE(from_file.ok()) << from_file.status().message();
  EXPECT_EQ(List(from_file->partitions()), (Strings{"north", "south"}));

  // A layer that does not name the field keeps the list.
  auto untouched = LoadServiceConfig({file, {{"AUGUR_DOMAIN", "4"}}, nullptr});
  ASSERT_TRUE(untouched.ok()) << untouched.status().message();
  EXPECT_EQ(List(untouched->partitions()), (Strings{"north", "south"}));

  auto from_env = LoadServiceConfig({file, {{"AUGUR_PARTITIONS", "east"}}, nullptr});
  ASSERT_TRUE(from_env.ok()) << from_env.status().message();
  EXPECT_EQ(List(from_env->partitions()), (Strings{"east"}));  // not north, south, east

  const cli::Arguments flags = Flags({"--partitions", "west", "--partitions", "centre"});
  auto from_flags = LoadServiceConfig({file, {{"AUGUR_PARTITIONS", "east"}}, &flags});
  ASSERT_TRUE(from_flags.ok()) << from_flags.status().message();
  EXPECT_EQ(List(from_flags->partitions()), (Strings{"west", "centre"}));
}

TEST(ServiceConfig, CommaListsAreSplitInTheEnvironmentAndInTheFlags) {
  auto env = LoadServiceConfig(
      {std::nullopt, With(With(kWithLibrary, "AUGUR_PARTITIONS", "a,b,c"), "AUGUR_TUNE", "drift_bits=3,min_rows=50"),
       nullptr});
  ASSERT_TRUE(env.ok()) << env.status().message();
  EXPECT_EQ(List(env->partitions()), (Strings{"a", "b", "c"}));
  EXPECT_EQ(List(env->tune()), (Strings{"drift_bits=3", "min_rows=50"}));

  // Commas inside a repeated flag, and the flag repeated: one list in order.
  const cli::Arguments flags = Flags({"--partitions=p,q", "--partitions", "r", "--tune", "floor=0.02,past_rows=150"});
  auto from_flags = LoadServiceConfig({std::nullopt, kWithLibrary, &flags});
  ASSERT_TRUE(from_flags.ok()) << from_flags.status().message();
  EXPECT_EQ(List(from_flags->partitions()), (Strings{"p", "q", "r"}));
  EXPECT_EQ(List(from_flags->tune()), (Strings{"floor=0.02", "past_rows=150"}));

  // Empty items (a trailing or doubled comma) are no partition.
  auto sloppy = LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_PARTITIONS", "a,,b,"), nullptr});
  ASSERT_TRUE(sloppy.ok()) << sloppy.status().message();
  EXPECT_EQ(List(sloppy->partitions()), (Strings{"a", "b"}));
}

TEST(ServiceConfig, TheTuneKnobsModeAndInitialModelReachTheMonitorConfig) {
  const cli::Arguments flags = Flags({"--tune", "drift_bits=3", "--tune", "past_rows=150,consult_every_s=30", "--mode",
                                      "thesis", "--initial-model", "B747"});
  auto config = LoadServiceConfig({std::nullopt, kWithLibrary, &flags});
  ASSERT_TRUE(config.ok()) << config.status().message();
  auto monitor = MonitorConfigFrom(*config);
  ASSERT_TRUE(monitor.ok()) << monitor.status().message();
  EXPECT_EQ(monitor->detector.augur.drift_bits, 3.0);
  EXPECT_EQ(monitor->consultation.past_rows, 150);
  EXPECT_EQ(monitor->scoring.consult_every_s, 30.0);
  EXPECT_EQ(monitor->detector.mode, DecisionMode::kThesis);
  EXPECT_EQ(monitor->initial_model, "B747");
  // An untouched knob keeps the monitor's default.
  EXPECT_EQ(monitor->scoring.min_rows, MonitorConfig{}.scoring.min_rows);
}

// ---- errors name the source and the field ------------------------------------------

TEST(ServiceConfig, ABadIntegerInTheEnvironmentNamesTheVariable) {
  for (const std::string bad : {"x", "5x", "", "3.5", " 7", "99999999999"}) {
    SCOPED_TRACE("AUGUR_DOMAIN='" + bad + "'");
    EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_DOMAIN", bad), nullptr}),
              "AUGUR_DOMAIN: '" + bad + "' is not an integer");
  }
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_STALE_AFTER_S", "nan"), nullptr}),
            "AUGUR_STALE_AFTER_S: 'nan' is not a number");
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_MAX_AIRCRAFT_RATE_HZ", "inf"), nullptr}),
            "AUGUR_MAX_AIRCRAFT_RATE_HZ: 'inf' is not a number");
}

TEST(ServiceConfig, ABadValueOfAFlagNamesTheFlag) {
  const cli::Arguments flags = Flags({"--max-aircraft", "many"});
  EXPECT_EQ(ErrorOf({std::nullopt, kWithLibrary, &flags}), "--max-aircraft: 'many' is not an integer");
  const cli::Arguments period = Flags({"--status-period-s", "5s"});
  EXPECT_EQ(ErrorOf({std::nullopt, kWithLibrary, &period}), "--status-period-s: '5s' is not a number");
}

TEST(ServiceConfig, AnUnknownFieldInTheFileIsReportedWithFileLineAndColumn) {
  // "bogus" is line 3; protobuf finds the name unknown with its tokenizer on the ':'
  // after it, column 6.
  const std::string file = WriteFile("augur.conf", "library: \"/srv/library.db\"\ndomain: 3\nbogus: 4\n");
  const std::string error = ErrorOf({file, {}, nullptr});
  EXPECT_EQ(error.rfind(file + ":3:6: ", 0), 0u) << error;
  EXPECT_TRUE(Contains(error, "bogus")) << error;
}

TEST(ServiceConfig, AValueOfTheWrongTypeInTheFileIsReportedWithItsPosition) {
  // The string starts line 2 at column 9.
  const std::string file = WriteFile("augur.conf", "library: \"/srv/library.db\"\ndomain: \"three\"\n");
  const std::string error = ErrorOf({file, {}, nullptr});
  EXPECT_EQ(error.rfind(file + ":2:9: ", 0), 0u) << error;
}

TEST(ServiceConfig, AMissingLibraryIsAnErrorThatSaysWhereToGiveIt) {
  const std::string error = ErrorOf({std::nullopt, {}, nullptr});
  EXPECT_TRUE(Contains(error, "library is required")) << error;
  EXPECT_TRUE(Contains(error, "--library")) << error;
  EXPECT_TRUE(Contains(error, "AUGUR_LIBRARY")) << error;
  // An empty value is no library either.
  EXPECT_TRUE(Contains(ErrorOf({std::nullopt, {{"AUGUR_LIBRARY", ""}}, nullptr}), "library is required"));
}

TEST(ServiceConfig, TheDomainMustBeAValidDdsDomainId) {
  // DDS domain ids 0..232 (Cyclone: a port number for each).
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_DOMAIN", "233"), nullptr}),
            "domain must be 0..232 (is 233) [set by AUGUR_DOMAIN]");
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_DOMAIN", "-1"), nullptr}),
            "domain must be 0..232 (is -1) [set by AUGUR_DOMAIN]");
  auto highest = LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_DOMAIN", "232"), nullptr});
  ASSERT_TRUE(highest.ok()) << highest.status().message();
  EXPECT_EQ(highest->domain(), 232);
}

TEST(ServiceConfig, StaleAfterBelowTheTelemetryDeadlineIsRefused) {
  // The publishers offer a Telemetry deadline of 10 s: a feed cannot be called stale
  // before DDS itself would miss a sample.
  ASSERT_EQ(AUGUR_WIRE_TELEMETRY_DEADLINE, 10 * 1000000000LL);
  const std::string error = ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_STALE_AFTER_S", "5"), nullptr});
  EXPECT_TRUE(Contains(error, "stale_after_s")) << error;
  EXPECT_TRUE(Contains(error, "Telemetry deadline")) << error;
  EXPECT_TRUE(Contains(error, "10 s (is 5)")) << error;
  EXPECT_TRUE(LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_STALE_AFTER_S", "10"), nullptr}).ok());
}

TEST(ServiceConfig, ForgettingIsNeverOrNoSoonerThanTheTelemetryDeadline) {
  EXPECT_TRUE(LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_FORGET_AFTER_S", "0"), nullptr}).ok());
  EXPECT_TRUE(LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_FORGET_AFTER_S", "10"), nullptr}).ok());
  const std::string error = ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_FORGET_AFTER_S", "9"), nullptr});
  EXPECT_EQ(error, "forget_after_s must be 0 (never) or 10..2592000 s (is 9) [set by AUGUR_FORGET_AFTER_S]");
  // A configuration older than the setting, with a long stale_after_s, still starts.
  EXPECT_TRUE(LoadServiceConfig({std::nullopt, With(kWithLibrary, "AUGUR_STALE_AFTER_S", "7200"), nullptr}).ok());
}

TEST(ServiceConfig, AnUnknownModeIsRefused) {
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_MODE", "fast"), nullptr}),
            "mode must be augur or thesis (is 'fast') [set by AUGUR_MODE]");
}

TEST(ServiceConfig, AnUnknownTuneKnobOrABadAssignmentIsRefusedUnderTune) {
  const std::string unknown = ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_TUNE", "speed_bits=3"), nullptr});
  EXPECT_EQ(unknown.rfind("tune: unknown knob 'speed_bits'", 0), 0u) << unknown;
  EXPECT_TRUE(Contains(unknown, "drift_bits")) << unknown;  // the knobs are listed
  const std::string no_value = ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_TUNE", "drift_bits"), nullptr});
  EXPECT_EQ(no_value.rfind("tune: ", 0), 0u) << no_value;
  EXPECT_TRUE(Contains(no_value, "KNOB=VALUE")) << no_value;
  // A known knob with a value the monitor refuses: its check, under tune.
  const std::string invalid = ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_TUNE", "min_rows=2"), nullptr});
  EXPECT_EQ(invalid.rfind("tune: ", 0), 0u) << invalid;
  EXPECT_TRUE(Contains(invalid, "scoring.min_rows")) << invalid;
}

TEST(ServiceConfig, NonFiniteOrOutOfRangeNumbersInTheFileAreRefusedByField) {
  // The text format reads nan and inf; the ranges refuse them.
  const struct {
    const char* line;
    const char* field;
  } cases[] = {
      {"stale_after_s: nan", "stale_after_s"},
      {"status_period_s: inf", "status_period_s"},
      {"health_period_s: 0.01", "health_period_s"},
      {"library_poll_s: 7200", "library_poll_s"},
      {"max_aircraft: 0", "max_aircraft"},
      {"max_aircraft_rate_hz: nan", "max_aircraft_rate_hz"},
      {"service_id: -1", "service_id"},
      {"partitions: \"\"", "partitions"},
      {"initial_model: \"\"", "initial_model"},
      {"forget_after_s: 5", "forget_after_s"},
      {"forget_after_s: -1", "forget_after_s"},
  };
  for (const auto& [line, field] : cases) {
    SCOPED_TRACE(line);
    const std::string file = WriteFile("augur.conf", std::string("library: \"/srv/library.db\"\n") + line + "\n");
    const std::string error = ErrorOf({file, {}, nullptr});
    EXPECT_EQ(error.rfind(field, 0), 0u) << error;
  }
}

TEST(ServiceConfig, AFileLargerThanOneMebibyteIsRefusedUnread) {
  // 1 MiB of comments is still a configuration file; one byte more is not.
  std::string text = "library: \"/srv/library.db\"\n";
  const std::size_t padding = (std::size_t{1} << 20) - text.size();
  text += "#" + std::string(padding - 2, 'x') + "\n";
  ASSERT_EQ(text.size(), std::size_t{1} << 20);
  const std::string fits = WriteFile("fits.conf", text);
  auto config = LoadServiceConfig({fits, {}, nullptr});
  ASSERT_TRUE(config.ok()) << config.status().message();
  EXPECT_EQ(config->library(), "/srv/library.db");

  const std::string large = WriteFile("large.conf", text + "\n");
  EXPECT_EQ(ErrorOf({large, {}, nullptr}), large + ": larger than 1 MiB, not a configuration file");
}

TEST(ServiceConfig, AMissingFileIsNotFoundAndNamed) {
  const std::string missing = TempPath("never-written.conf");
  auto config = LoadServiceConfig({missing, kWithLibrary, nullptr});
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(config.status().message().rfind(missing + ": cannot read the configuration file", 0), 0u)
      << config.status().message();
}

// ---- the printed configuration and --help --------------------------------------------

ServiceConfig EveryFieldSet() {
  ServiceConfig config;
  config.set_library("/srv/augur/a \"quoted\" \\ library.db");  // escapes in the text format
  config.set_domain(17);
  config.add_partitions("north");
  config.add_partitions("south-east");
  config.set_service_id(42);
  config.set_mode("thesis");
  config.set_initial_model("B747");
  config.set_stale_after_s(12.345678901234567);
  config.set_status_period_s(0.1 + 0.2);  // 0.30000000000000004: needs all 17 digits
  config.set_health_period_s(3);
  config.set_library_poll_s(0.5);
  config.set_max_aircraft(300);
  config.set_max_aircraft_rate_hz(12.5);
  config.add_tune("drift_bits=3");
  config.add_tune("past_rows=150");
  config.set_forget_after_s(7200);
  config.set_max_time_jump_s(600);
  config.set_max_new_aircraft_rate_hz(250);
  config.set_forget_unproven_after_s(45);
  return config;
}

ServiceConfig Reparsed(const std::string& text) {
  ServiceConfig config;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &config)) << text;
  return config;
}

TEST(ServiceConfig, TheFormattedConfigurationParsesBackToTheSameConfiguration) {
  const ServiceConfig config = EveryFieldSet();
  ASSERT_TRUE(ValidateServiceConfig(config).ok()) << ValidateServiceConfig(config).message();
  const std::string text = FormatServiceConfig(config);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(Reparsed(text), config)) << text;
  // One field per line, each after its help: 17 comments and 19 values (two lists of 2).
  int comments = 0, values = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    (text[start] == '#' ? comments : values) += 1;
    start = end + 1;
  }
  EXPECT_EQ(comments, ServiceConfig::descriptor()->field_count());
  EXPECT_EQ(values, 19);
  // The same file is a configuration file the service reads.
  auto loaded = LoadServiceConfig({WriteFile("printed.conf", text), {}, nullptr});
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(*loaded, config));
}

TEST(ServiceConfig, TheFormattedDefaultsSayWhatIsUnsetAndParseBack) {
  const ServiceConfig defaults = DefaultServiceConfig();
  const std::string text = FormatServiceConfig(defaults);
  EXPECT_TRUE(Contains(text, "# library: (none)\n")) << text;
  EXPECT_TRUE(Contains(text, "# partitions: (none)\n")) << text;
  EXPECT_TRUE(Contains(text, "# tune: (none)\n")) << text;
  EXPECT_TRUE(Contains(text, "\ndomain: 0\n")) << text;
  EXPECT_TRUE(Contains(text, "\nmode: \"augur\"\n")) << text;
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(Reparsed(text), defaults)) << text;
}

TEST(ServiceConfig, HelpNamesEveryFieldsFlagAndEnvironmentVariable) {
  // Written out by hand: a new field must come with its flag and variable here.
  const struct {
    const char* flag;
    const char* variable;
    bool repeatable;
  } expected[] = {
      {"library", "AUGUR_LIBRARY", false},
      {"domain", "AUGUR_DOMAIN", false},
      {"partitions", "AUGUR_PARTITIONS", true},
      {"service-id", "AUGUR_SERVICE_ID", false},
      {"mode", "AUGUR_MODE", false},
      {"initial-model", "AUGUR_INITIAL_MODEL", false},
      {"stale-after-s", "AUGUR_STALE_AFTER_S", false},
      {"status-period-s", "AUGUR_STATUS_PERIOD_S", false},
      {"health-period-s", "AUGUR_HEALTH_PERIOD_S", false},
      {"library-poll-s", "AUGUR_LIBRARY_POLL_S", false},
      {"max-aircraft", "AUGUR_MAX_AIRCRAFT", false},
      {"max-aircraft-rate-hz", "AUGUR_MAX_AIRCRAFT_RATE_HZ", false},
      {"tune", "AUGUR_TUNE", true},
      {"forget-after-s", "AUGUR_FORGET_AFTER_S", false},
      {"max-time-jump-s", "AUGUR_MAX_TIME_JUMP_S", false},
      {"max-new-aircraft-rate-hz", "AUGUR_MAX_NEW_AIRCRAFT_RATE_HZ", false},
      {"forget-unproven-after-s", "AUGUR_FORGET_UNPROVEN_AFTER_S", false},
  };
  ASSERT_EQ(ServiceConfig::descriptor()->field_count(), static_cast<int>(std::size(expected)));
  const auto& options = ConfigOptions();
  ASSERT_EQ(options.size(), std::size(expected));
  const std::string help = cli::FormatOptions(options);
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    SCOPED_TRACE(expected[i].flag);
    const std::string field = ServiceConfig::descriptor()->field(static_cast<int>(i))->name();
    EXPECT_EQ(EnvironmentName(field), expected[i].variable);
    EXPECT_EQ(options[i].name, expected[i].flag);
    EXPECT_EQ(options[i].repeatable, expected[i].repeatable);
    EXPECT_TRUE(Contains(help, "--" + std::string(expected[i].flag) + " ")) << help;
    EXPECT_TRUE(Contains(help, "[" + std::string(expected[i].variable) + "]")) << help;
  }
  // The settings table's help, with the range and the default, is the flag's.
  EXPECT_TRUE(Contains(help, "DDS domain id, 0..232 (default 0) [AUGUR_DOMAIN]")) << help;
}

// ---- the settings' table -----------------------------------------------------------

using google::protobuf::FieldDescriptor;

TEST(ServiceSettings, EveryFieldOfTheProtoHasOneRowOfItsTypeAndEveryRowAField) {
  const auto* descriptor = ServiceConfig::descriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    SCOPED_TRACE(field->name());
    const auto* number = FindNumericSetting(field->name());
    const auto* text = FindTextSetting(field->name());
    ASSERT_TRUE((number != nullptr) != (text != nullptr)) << "a field needs exactly one row";
    if (number) {
      EXPECT_FALSE(field->is_repeated());
      EXPECT_EQ(field->cpp_type(),
                number->integer() ? FieldDescriptor::CPPTYPE_INT32 : FieldDescriptor::CPPTYPE_DOUBLE);
    } else {
      EXPECT_EQ(field->cpp_type(), FieldDescriptor::CPPTYPE_STRING);
      EXPECT_TRUE(!text->default_value || !field->is_repeated()) << "a list has no default";
    }
  }
  for (const auto& setting : NumericSettings())
    EXPECT_NE(descriptor->FindFieldByName(std::string(setting.name)), nullptr) << setting.name;
  for (const auto& setting : TextSettings())
    EXPECT_NE(descriptor->FindFieldByName(std::string(setting.name)), nullptr) << setting.name;
  EXPECT_EQ(NumericSettings().size() + TextSettings().size(), static_cast<std::size_t>(descriptor->field_count()));
}

TEST(ServiceSettings, TheRowsComeInTheProtosOrder) {
  // The help and --check-config list the fields in the proto's order; the tables read alike.
  const auto* descriptor = ServiceConfig::descriptor();
  std::size_t number = 0, text = 0;
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const std::string& name = descriptor->field(i)->name();
    if (number < NumericSettings().size() && NumericSettings()[number].name == name)
      ++number;
    else if (text < TextSettings().size() && TextSettings()[text].name == name)
      ++text;
    else
      ADD_FAILURE() << name << " out of order";
  }
}

TEST(ServiceSettings, EveryDefaultLiesWithinItsRange) {
  for (const auto& setting : NumericSettings()) {
    SCOPED_TRACE(std::string(setting.name));
    EXPECT_LE(setting.range.low, setting.Default());
    EXPECT_LE(setting.Default(), setting.range.high);
    EXPECT_TRUE(setting.CheckValue(setting.Default()).ok()) << setting.CheckValue(setting.Default()).message();
  }
}

TEST(ServiceSettings, TheDefaultsAreTheInitialisersOfWhatTheServiceRuns) {
  // One default each: the fleet's and the monitor's own, not a copy.
  const ServiceConfig defaults = DefaultServiceConfig();
  const FleetConfig fleet;
  EXPECT_EQ(defaults.stale_after_s(), fleet.stale_after_s);
  EXPECT_EQ(defaults.forget_after_s(), fleet.forget_after_s);
  EXPECT_EQ(defaults.max_aircraft(), fleet.max_aircraft);
  EXPECT_EQ(defaults.max_aircraft_rate_hz(), fleet.max_aircraft_rate_hz);
  EXPECT_EQ(defaults.max_new_aircraft_rate_hz(), fleet.max_new_aircraft_rate_hz);
  EXPECT_EQ(defaults.forget_unproven_after_s(), fleet.forget_unproven_after_s);
  EXPECT_EQ(defaults.max_time_jump_s(), MonitorConfig{}.max_time_jump_s);
  EXPECT_EQ(defaults.initial_model(), MonitorConfig{}.initial_model);
  EXPECT_EQ(defaults.mode(), DecisionModeName(MonitorConfig{}.detector.mode));
  EXPECT_EQ(defaults.status_period_s(), ServiceSettings{}.status_period_s);
}

TEST(ServiceSettings, AValueOutOfRangeNamesTheFieldTheRangeAndTheUnit) {
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_STATUS_PERIOD_S", "0.01"), nullptr}),
            "status_period_s must be 0.05..3600 s (is 0.01) [set by AUGUR_STATUS_PERIOD_S]");
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_MAX_NEW_AIRCRAFT_RATE_HZ", "0"), nullptr}),
            "max_new_aircraft_rate_hz must be 0.01..1e+09 Hz (is 0) [set by AUGUR_MAX_NEW_AIRCRAFT_RATE_HZ]");
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_MAX_TIME_JUMP_S", "0.5"), nullptr}),
            "max_time_jump_s must be 1..1e+10 s (is 0.5) [set by AUGUR_MAX_TIME_JUMP_S]");
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_STALE_AFTER_S", "5"), nullptr}),
            "stale_after_s must be at least the Telemetry deadline the publishers offer, 10 s (is 5) "
            "[set by AUGUR_STALE_AFTER_S]");
  // A tuned knob out of range: its name, member, range and unit, under tune.
  EXPECT_EQ(ErrorOf({std::nullopt, With(kWithLibrary, "AUGUR_TUNE", "threshold_bits=0"), nullptr}),
            "tune: threshold_bits (detector.augur.threshold_bits) must be more than 0 bits (is 0) [set by AUGUR_TUNE]");
}

TEST(ServiceSettings, TheHelpOfEveryFieldSaysItsRangeAndDefault) {
  const std::string help = cli::FormatOptions(ConfigOptions());
  for (const auto& setting : NumericSettings()) {
    SCOPED_TRACE(std::string(setting.name));
    EXPECT_TRUE(Contains(help, setting.Describe() + " [")) << help;
    EXPECT_TRUE(Contains(setting.Describe(), setting.range.Text(setting.unit)));
    EXPECT_TRUE(Contains(setting.Describe(), "(default " + SettingNumber(setting.Default())));
  }
  EXPECT_TRUE(
      Contains(help, "STALE; at least the Telemetry deadline, 10..86400 s (default 10 s) [AUGUR_STALE_AFTER_S]"))
      << help;
  EXPECT_TRUE(Contains(help, "0 (never) or 10..2592000 s (default 3600 s) [AUGUR_FORGET_AFTER_S]")) << help;
  EXPECT_TRUE(Contains(help, "(default augur) [AUGUR_MODE]")) << help;
  EXPECT_TRUE(Contains(help, "(default B4) [AUGUR_INITIAL_MODEL]")) << help;
  // --check-config prints the same line above each field.
  const std::string printed = FormatServiceConfig(DefaultServiceConfig());
  EXPECT_TRUE(Contains(printed, "# " + SettingHelp("stale_after_s") + "\nstale_after_s: 10\n")) << printed;
}

TEST(ServiceSettings, TheExampleConfigurationLoadsAndSetsTheDefaults) {
  // deploy/augur-service.conf shows the settings at their defaults: they agree with the table.
  auto example = LoadServiceConfig({AUGUR_EXAMPLE_CONFIG, {}, nullptr});
  ASSERT_TRUE(example.ok()) << example.status().message();
  ServiceConfig expected = DefaultServiceConfig();
  expected.set_library(example->library());
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(*example, expected)) << example->DebugString();
}

}  // namespace
}  // namespace augur::service::node
