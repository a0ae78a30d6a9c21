#include "service_config.h"

#include <google/protobuf/text_format.h>

#include <charconv>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "augur/number_text.h"
#include "augur/service/monitor_settings.h"
#include "augur/text_proto.h"
#include "service_settings.h"

extern char** environ;

namespace augur::service::node {
namespace {

using google::protobuf::FieldDescriptor;

constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;
constexpr int kMaxNesting = 4;  // the file is flat

std::string FlagName(const FieldDescriptor* field) {
  std::string name = field->name();
  for (char& c : name)
    if (c == '_') c = '-';
  return name;
}

std::vector<std::string_view> SplitCommas(std::string_view text) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}

// Sets (or, for a repeated field, adds) one value given as text by `source`.
Status SetFromText(ServiceConfig& config, const FieldDescriptor* field, std::string_view text,
                   const std::string& source) {
  const auto* reflection = config.GetReflection();
  const auto bad = [&](const char* what) {
    return Status::InvalidArgument(source + ": '" + std::string(text) + "' is not " + what);
  };
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_STRING:
      if (field->is_repeated())
        reflection->AddString(&config, field, std::string(text));
      else
        reflection->SetString(&config, field, std::string(text));
      return Status::Ok();
    case FieldDescriptor::CPPTYPE_INT32: {
      std::int32_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || error != std::errc() || end != text.data() + text.size()) return bad("an integer");
      reflection->SetInt32(&config, field, value);
      return Status::Ok();
    }
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      double value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return bad("a number");
      reflection->SetDouble(&config, field, value);
      return Status::Ok();
    }
    default: return Status::Internal(source + ": the field's type has no text reading");
  }
}

// A layer's repeated fields replace the earlier ones'; its set fields override them.
void Overlay(ServiceConfig& base, const ServiceConfig& layer) {
  const auto* descriptor = ServiceConfig::descriptor();
  const auto* reflection = base.GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    if (field->is_repeated() && reflection->FieldSize(layer, field) > 0) reflection->ClearField(&base, field);
  }
  base.MergeFrom(layer);
}

Result<ServiceConfig> ReadConfigFile(const std::string& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return Status::NotFound(path + ": cannot read the configuration file (" + error.message() + ")");
  if (size > kMaxConfigBytes) return Status::InvalidArgument(path + ": larger than 1 MiB, not a configuration file");
  std::ifstream in(path, std::ios::binary);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  if (!in.good() && !in.eof()) return Status::DataLoss(path + ": read failed");
  return ParseTextProto<ServiceConfig>(text, path, "service configuration (text format)", kMaxNesting);
}

// A numeric field's value, whichever its type (the table's test keeps them int32 or double).
double NumberOf(const ServiceConfig& config, const FieldDescriptor* field) {
  const auto* reflection = config.GetReflection();
  return field->cpp_type() == FieldDescriptor::CPPTYPE_INT32 ? reflection->GetInt32(config, field)
                                                             : reflection->GetDouble(config, field);
}

}  // namespace

ServiceConfig DefaultServiceConfig() {
  ServiceConfig config;
  const auto* descriptor = ServiceConfig::descriptor();
  const auto* reflection = config.GetReflection();
  for (const auto& setting : NumericSettings()) {  // each names a field of its type (config_test)
    const FieldDescriptor* field = descriptor->FindFieldByName(std::string(setting.name));
    if (field->cpp_type() == FieldDescriptor::CPPTYPE_INT32)
      reflection->SetInt32(&config, field, static_cast<std::int32_t>(setting.Default()));
    else
      reflection->SetDouble(&config, field, setting.Default());
  }
  for (const auto& setting : TextSettings())
    if (setting.default_value)
      reflection->SetString(&config, descriptor->FindFieldByName(std::string(setting.name)), setting.default_value());
  return config;
}

const std::vector<cli::Option>& ConfigOptions() {
  static std::deque<std::string> texts;  // cli::Option holds views into these
  static const std::vector<cli::Option> options = [] {
    std::vector<cli::Option> list;
    const auto* descriptor = ServiceConfig::descriptor();
    for (int i = 0; i < descriptor->field_count(); ++i) {
      const FieldDescriptor* field = descriptor->field(i);
      const auto type = field->cpp_type();
      const std::string& name = texts.emplace_back(FlagName(field));
      const std::string& value_name = texts.emplace_back(type == FieldDescriptor::CPPTYPE_INT32    ? "N"
                                                         : type == FieldDescriptor::CPPTYPE_DOUBLE ? "X"
                                                         : field->is_repeated()                    ? "A,B"
                                                                                                   : "TEXT");
      const std::string& help =
          texts.emplace_back(SettingHelp(field->name()) + " [" + EnvironmentName(field->name()) + "]");
      list.push_back({name, value_name, help, field->is_repeated()});
    }
    return list;
  }();
  return options;
}

std::string EnvironmentName(const std::string& field) {
  std::string name = "AUGUR_";
  for (char c : field) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

std::map<std::string, std::string> AugurEnvironment() {
  std::map<std::string, std::string> found;
  for (char** entry = environ; *entry; ++entry) {
    const std::string_view text = *entry;
    const auto eq = text.find('=');
    if (text.starts_with("AUGUR_") && eq != std::string_view::npos)
      found.emplace(std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)));
  }
  return found;
}

Result<ServiceConfig> LoadServiceConfig(const ConfigSources& sources) {
  ServiceConfig config = DefaultServiceConfig();
  const auto* descriptor = ServiceConfig::descriptor();
  std::map<std::string, std::string> origin;  // field -> the source that set it last
  if (sources.file) {
    AUGUR_ASSIGN_OR_RETURN(auto file, ReadConfigFile(*sources.file));
    Overlay(config, file);
    std::vector<const FieldDescriptor*> set;
    file.GetReflection()->ListFields(file, &set);
    for (const FieldDescriptor* field : set) origin[field->name()] = *sources.file;
  }
  const auto layer = [&](auto values_of) -> Status {
    ServiceConfig overrides;
    for (int i = 0; i < descriptor->field_count(); ++i) {
      const FieldDescriptor* field = descriptor->field(i);
      for (const auto& [source, text] : values_of(field)) {
        origin[field->name()] = source;
        if (!field->is_repeated()) {
          AUGUR_RETURN_IF_ERROR(SetFromText(overrides, field, text, source));
          continue;
        }
        for (std::string_view part : SplitCommas(text))
          if (!part.empty()) AUGUR_RETURN_IF_ERROR(SetFromText(overrides, field, part, source));
      }
    }
    Overlay(config, overrides);
    return Status::Ok();
  };
  using Values = std::vector<std::pair<std::string, std::string>>;
  AUGUR_RETURN_IF_ERROR(layer([&](const FieldDescriptor* field) {
    const std::string name = EnvironmentName(field->name());
    const auto it = sources.environment.find(name);
    return it == sources.environment.end() ? Values{} : Values{{name, it->second}};
  }));
  if (sources.flags)
    AUGUR_RETURN_IF_ERROR(layer([&](const FieldDescriptor* field) {
      Values values;
      for (const auto& text : sources.flags->Values(FlagName(field))) values.emplace_back("--" + FlagName(field), text);
      return values;
    }));
  // A setting's error names where the setting came from.
  if (Status valid = ValidateServiceConfig(config); !valid.ok()) {
    const std::string& message = valid.message();
    for (const auto& [field, source] : origin)
      if (message.starts_with(field + " ") || message.starts_with(field + ":"))
        return Status::InvalidArgument(message + " [set by " + source + "]");
    return valid;
  }
  return config;
}

std::vector<std::string> UnknownEnvironment(const std::map<std::string, std::string>& environment) {
  std::vector<std::string> unknown;
  const auto* descriptor = ServiceConfig::descriptor();
  for (const auto& [name, value] : environment) {
    bool known = false;
    for (int i = 0; i < descriptor->field_count() && !known; ++i)
      known = EnvironmentName(descriptor->field(i)->name()) == name;
    if (!known) unknown.push_back(name);
  }
  return unknown;
}

Status ValidateServiceConfig(const ServiceConfig& config) {
  if (config.library().empty())
    return Status::InvalidArgument(
        "library is required: the mask library's file (--library, AUGUR_LIBRARY or "
        "`library:` in the configuration file)");
  const auto* descriptor = ServiceConfig::descriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    if (const auto* setting = FindNumericSetting(field->name()))
      AUGUR_RETURN_IF_ERROR(setting->CheckValue(NumberOf(config, field)));
  }
  for (const auto& partition : config.partitions())
    if (partition.empty() || partition.size() > 256)
      return Status::InvalidArgument("partitions: a partition name has 1..256 characters");
  auto monitor = MonitorConfigFrom(config);
  return monitor.ok() ? Status::Ok() : monitor.status();
}

Result<MonitorConfig> MonitorConfigFrom(const ServiceConfig& config) {
  MonitorConfig monitor;
  if (config.mode() == "augur")
    monitor.detector.mode = DecisionMode::kAugur;
  else if (config.mode() == "thesis")
    monitor.detector.mode = DecisionMode::kThesis;
  else
    return Status::InvalidArgument("mode must be augur or thesis (is '" + config.mode() + "')");
  if (config.initial_model().empty()) return Status::InvalidArgument("initial_model must name a library model");
  monitor.initial_model = config.initial_model();
  monitor.max_time_jump_s = config.max_time_jump_s();
  for (const auto& assignment : config.tune())
    AUGUR_RETURN_IF_ERROR(TuneMonitor(monitor, assignment).WithContext("tune"));
  AUGUR_RETURN_IF_ERROR(monitor.Validate().WithContext("tune"));
  return monitor;
}

std::string FormatServiceConfig(const ServiceConfig& config) {
  google::protobuf::TextFormat::Printer printer;
  const auto* descriptor = ServiceConfig::descriptor();
  const auto* reflection = config.GetReflection();
  std::string out;
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    out += "# " + SettingHelp(field->name()) + "\n";
    const int count = field->is_repeated() ? reflection->FieldSize(config, field) : reflection->HasField(config, field);
    if (count == 0) out += "# " + field->name() + ": (none)\n";
    for (int k = 0; k < count; ++k) {
      std::string value;
      printer.PrintFieldValueToString(config, field, field->is_repeated() ? k : -1, &value);
      out += field->name() + ": " + value + "\n";
    }
  }
  return out;
}

}  // namespace augur::service::node
