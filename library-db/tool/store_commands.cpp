// init, list, show, remove, enable, disable, priority, rules, export, import, verify.
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "augur/library/exchange.h"
#include "augur/library/priority_rules.h"
#include "augur/number_text.h"
#include "augur/printable.h"
#include "commands.h"

namespace augur::library::tool {
namespace {

Result<int> ParseInt(const std::string& text, const std::string& what) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return Status::InvalidArgument(what + ": '" + text + "' is not an integer");
  return value;
}

// The one positional argument a command needs.
Result<std::string> OneName(const cli::Arguments& args, const char* what) {
  if (args.positional().size() != 1) return Status::InvalidArgument(std::string("give one ") + what);
  return args.positional().front();
}

int RunInit(const cli::Arguments& args) {
  if (Status s = WriteLibrary(args, [](Library&) { return Status::Ok(); }); !s.ok()) return Fail(s);
  std::cout << "library ready: " << LibraryPath(args) << "\n";
  return cli::kExitOk;
}

int RunList(const cli::Arguments& args) {
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  auto models = library->List();
  if (!models.ok()) return Fail(models.status());
  if (models->empty()) {
    std::cout << "no models in " << library->path() << "\n";
    return cli::kExitOk;
  }
  std::printf("%-16s %-8s %8s %10s  %-18s %s\n", "model", "state", "priority", "interval", "outputs", "tags");
  for (const auto& m : *models) {
    std::string outputs, tags;
    for (const auto& o : m.outputs) outputs += (outputs.empty() ? "" : ",") + o;
    for (const auto& t : m.tags) tags += (tags.empty() ? "" : ",") + t;
    // Names are validated when they enter, not when a file written behind the tool's
    // back is read: every text of a model is shown Printable.
    std::printf("%-16s %-8s %8d %8s s  %-18s %s\n", Printable(m.name).c_str(), m.enabled ? "enabled" : "disabled",
                m.priority, FormatSignificant(m.sampling_interval_s).c_str(), Printable(outputs).c_str(),
                Printable(tags).c_str());
  }
  return cli::kExitOk;
}

std::string MaskRows(const v1::MaskMatrix& mask, const std::string& indent) {
  std::string out;
  for (unsigned r = 0; r < mask.rows(); ++r) {
    out += indent;
    for (unsigned c = 0; c < mask.columns(); ++c) {
      char cell[8];
      std::snprintf(cell, sizeof cell, "%3d", mask.cells(static_cast<int>(r * mask.columns() + c)));
      out += cell;
    }
    out += "\n";
  }
  return out;
}

// `label` and a text of several lines from the library, its later lines indented under
// its first, so they read as part of it.
std::string Hanging(const std::string& label, const std::string& text) {
  std::string out = label;
  for (char c : Printable(text, TextShape::kMultiLine)) {
    out += c;
    if (c == '\n') out.append(label.size(), ' ');
  }
  return out;
}

// Every text of the model is shown Printable: an imported file may hold anything in
// them, and a library file written behind the tool's back even in its names.
void PrintModel(const v1::Model& m) {
  std::cout << Hanging("model " + Printable(m.name()) + ": ", m.description()) << "\n"
            << "  " << (m.enabled() ? "enabled" : "disabled") << ", priority " << m.priority() << ", sampling interval "
            << FormatSignificant(m.sampling_interval_s()) << " s";
  if (!m.tags().empty()) {
    std::cout << ", tags";
    for (const auto& t : m.tags()) std::cout << " " << Printable(t);
  }
  std::cout << "\n";
  if (m.has_provenance()) {
    const auto& p = m.provenance();
    std::cout << "  learned: " << Printable(p.method());
    if (!p.scenario().empty()) std::cout << " (" << Printable(p.scenario()) << ")";
    for (const auto& r : p.recordings()) std::cout << " " << Printable(r);
    if (!p.seeds().empty()) {
      std::cout << ", seeds";
      for (auto s : p.seeds()) std::cout << " " << s;
    }
    if (!p.learned_at_utc().empty()) std::cout << ", " << Printable(p.learned_at_utc());
    if (!p.tool_version().empty()) std::cout << ", " << Printable(p.tool_version());
    if (!p.sensors().empty()) std::cout << ", sensed through " << Printable(p.sensors()) << " sensors";
    std::cout << "\n";
  }
  if (!m.excitation().empty()) {
    std::cout << "  excitation (rms deviation on the normal flight)";
    for (const auto& e : m.excitation())
      std::cout << " " << Printable(e.telemetry_field()) << " " << FormatSignificant(e.rms_deviation());
    std::cout << "\n";
  }
  std::cout << "  variables\n";
  int name_width = 6;  // a trim's name is its field's: the column widens for it
  for (const auto& v : m.variables()) name_width = std::max(name_width, static_cast<int>(Printable(v.name()).size()));
  std::printf("    %-3s %-*s %-7s %-18s %-10s %-6s %s\n", "col", name_width, "name", "role", "field", "prep", "levels",
              "from-matrix (lower | inner | upper)");
  for (int i = 0; i < m.variables_size(); ++i) {
    const auto& v = m.variables(i);
    std::string limits;
    if (v.preprocessing() != v1::PREPROCESSING_LEVELS) {
      limits = FormatSignificant(v.lower_limit()) + " |";
      for (double l : v.inner_landmarks()) limits += " " + FormatSignificant(l);
      limits += " | " + FormatSignificant(v.upper_limit());
    }
    const char* prep = v.preprocessing() == v1::PREPROCESSING_LEVELS      ? "levels"
                       : v.preprocessing() == v1::PREPROCESSING_DEVIATION ? "deviation"
                                                                          : "raw";
    std::printf("    %-3d %-*s %-7s %-18s %-10s %-6u %s\n", i, name_width, Printable(v.name()).c_str(),
                v.role() == v1::ROLE_OUTPUT ? "output" : "input", Printable(v.telemetry_field()).c_str(), prep,
                v.levels(), limits.c_str());
  }
  std::cout << "  masks (rows oldest first, columns as the variables)\n";
  for (const auto& masks : m.masks()) {
    const auto& r = masks.mask();
    std::cout << "    " << Printable(masks.output()) << ": Q " << FormatFixed(r.quality(), 4) << ", H_m "
              << FormatFixed(r.entropy_hm(), 4) << ", H_r " << FormatFixed(r.entropy_hr(), 4) << ", "
              << masks.runner_ups_size() << " runner-up(s), " << masks.training_counts_size() << " training states"
              << (masks.sensed_training_counts().empty()
                      ? ""
                      : ", " + std::to_string(masks.sensed_training_counts_size()) + " sensed")
              << "\n"
              << MaskRows(r.mask(), "      ");
  }
  if (m.has_strategy()) {
    std::cout << Hanging("  strategy: ", m.strategy().text());
    for (const auto& [name, value] : m.strategy().parameters()) std::cout << " " << Printable(name) << "=" << value;
    std::cout << "\n";
  }
}

int RunShow(const cli::Arguments& args) {
  auto name = OneName(args, "model name");
  if (!name.ok()) return Usage("show: " + name.status().message());
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  auto model = library->Get(*name);
  if (!model.ok()) return Fail(model.status());
  if (args.Has("json")) {
    std::string json;
    google::protobuf::util::JsonPrintOptions options;
    options.preserve_proto_field_names = true;
    options.add_whitespace = true;
    if (!google::protobuf::util::MessageToJsonString(*model, &json, options).ok())
      return Fail(Status::Internal("model '" + *name + "' has no JSON form"));
    std::cout << json;
  } else {
    PrintModel(*model);
  }
  return cli::kExitOk;
}

int RunRemove(const cli::Arguments& args) {
  auto name = OneName(args, "model name");
  if (!name.ok()) return Usage("remove: " + name.status().message());
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  if (Status s = library->Remove(*name); !s.ok()) return Fail(s);
  std::cout << "removed " << *name << "\n";
  return cli::kExitOk;
}

int SetEnabled(const cli::Arguments& args, bool enabled) {
  auto name = OneName(args, "model name");
  if (!name.ok()) return Usage(name.status().message());
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  if (Status s = library->SetEnabled(*name, enabled); !s.ok()) return Fail(s);
  std::cout << *name << (enabled ? " enabled\n" : " disabled\n");
  return cli::kExitOk;
}
int RunEnable(const cli::Arguments& args) { return SetEnabled(args, true); }
int RunDisable(const cli::Arguments& args) { return SetEnabled(args, false); }

int RunPriority(const cli::Arguments& args) {
  if (args.positional().size() != 2) return Usage("priority: give a model name and a number");
  auto priority = ParseInt(args.positional()[1], "priority");
  if (!priority.ok()) return Fail(priority.status());
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  if (Status s = library->SetPriority(args.positional()[0], *priority); !s.ok()) return Fail(s);
  std::cout << args.positional()[0] << " priority " << *priority << "\n";
  return cli::kExitOk;
}

// "mean_airspeed_ft_s<350", "tag=cruise", "outcome:B5=put_aside".
Status ParseCondition(const std::string& text, v1::Clause& clause) {
  if (text.starts_with("tag=")) {
    clause.set_aircraft_tag(text.substr(4));
    return Status::Ok();
  }
  if (text.starts_with("outcome:")) {
    ConsultationContext context;
    AUGUR_RETURN_IF_ERROR(ParseContext(text, context));
    clause.mutable_outcome()->set_model(context.outcomes.begin()->first);
    clause.mutable_outcome()->set_verdict(context.outcomes.begin()->second);
    return Status::Ok();
  }
  const std::pair<const char*, v1::Comparison> comparisons[] = {{"<=", v1::COMPARISON_LESS_EQUAL},
                                                                {">=", v1::COMPARISON_GREATER_EQUAL},
                                                                {"<", v1::COMPARISON_LESS},
                                                                {">", v1::COMPARISON_GREATER}};
  for (const auto& [symbol, comparison] : comparisons) {
    const auto at = text.find(symbol);
    if (at == std::string::npos || at == 0) continue;
    const std::string value = text.substr(at + std::string(symbol).size());
    double number = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
    if (value.empty() || error != std::errc() || end != value.data() + value.size())
      return Status::InvalidArgument("--when " + text + ": '" + value + "' is not a number");
    auto* feature = clause.mutable_feature();
    feature->set_feature(text.substr(0, at));
    feature->set_comparison(comparison);
    feature->set_value(number);
    return Status::Ok();
  }
  return Status::InvalidArgument("--when " + text + ": not FEATURE<N (or <=, >, >=), tag=TAG or outcome:MODEL=VERDICT");
}

Result<v1::Rule> RuleFromArguments(const cli::Arguments& args) {
  if (args.positional().size() != 2) return Status::InvalidArgument("rules add: give the rule's name");
  v1::Rule rule;
  rule.set_name(args.positional()[1]);
  if (auto order = args.Value("order")) {
    AUGUR_ASSIGN_OR_RETURN(auto value, ParseInt(*order, "--order"));
    rule.set_order(value);
  }
  rule.set_reason(args.Value("reason").value_or(""));
  for (const auto& when : args.Values("when")) AUGUR_RETURN_IF_ERROR(ParseCondition(when, *rule.add_conditions()));
  const std::string target = args.Value("target").value_or("");
  if (target == "all")
    rule.mutable_target()->set_all(true);
  else if (target.starts_with("model:"))
    rule.mutable_target()->set_model(target.substr(6));
  else if (target.starts_with("tag:"))
    rule.mutable_target()->set_tag(target.substr(4));
  else
    return Status::InvalidArgument("--target must be model:NAME, tag:TAG or all");
  const std::string effect = args.Value("effect").value_or("");
  if (effect == "exclude")
    rule.mutable_effect()->set_exclude(true);
  else if (effect == "first")
    rule.mutable_effect()->set_try_first(true);
  else if (effect.starts_with("raise:") || effect.starts_with("lower:")) {
    AUGUR_ASSIGN_OR_RETURN(auto amount, ParseInt(effect.substr(6), "--effect"));
    if (effect[0] == 'r')
      rule.mutable_effect()->set_raise(amount);
    else
      rule.mutable_effect()->set_lower(amount);
  } else {
    return Status::InvalidArgument("--effect must be raise:N, lower:N, exclude or first");
  }
  return rule;
}

// The rule in words, Printable: a feature, a tag or the reason may hold any text.
std::string DescribeRule(const v1::Rule& rule) {
  std::string text = rule.name() + " (order " + std::to_string(rule.order()) + "): when";
  if (rule.conditions().empty()) text += " always";
  for (int i = 0; i < rule.conditions_size(); ++i) {
    const auto& c = rule.conditions(i);
    text += i ? " and " : " ";
    if (c.has_feature())
      text += c.feature().feature() + " " +
              (c.feature().comparison() == v1::COMPARISON_LESS         ? "<"
               : c.feature().comparison() == v1::COMPARISON_LESS_EQUAL ? "<="
               : c.feature().comparison() == v1::COMPARISON_GREATER    ? ">"
                                                                       : ">=") +
              " " + FormatSignificant(c.feature().value());
    else if (c.test_case() == v1::Clause::kAircraftTag)
      text += "the aircraft is tagged " + c.aircraft_tag();
    else
      text += c.outcome().model() + " was " + v1::Verdict_Name(c.outcome().verdict());
  }
  const auto& t = rule.target();
  text += ", " + (t.select_case() == v1::Selector::kModel ? "model " + t.model()
                  : t.select_case() == v1::Selector::kTag ? "models tagged " + t.tag()
                                                          : std::string("every model"));
  const auto& e = rule.effect();
  text += e.change_case() == v1::Effect::kRaise     ? ": raise by " + std::to_string(e.raise())
          : e.change_case() == v1::Effect::kLower   ? ": lower by " + std::to_string(e.lower())
          : e.change_case() == v1::Effect::kExclude ? ": exclude"
                                                    : ": try first";
  if (!rule.reason().empty()) text += " — " + rule.reason();
  return Printable(text);
}

int RunRules(const cli::Arguments& args) {
  if (args.positional().empty()) return Usage("rules: give add, list, remove or explain");
  const std::string& verb = args.positional().front();
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  if (verb == "add") {
    auto rule = RuleFromArguments(args);
    if (!rule.ok()) return Fail(rule.status());
    if (Status s = library->AddRule(*rule); !s.ok()) return Fail(s);
    std::cout << "added rule " << DescribeRule(*rule) << "\n";
    return cli::kExitOk;
  }
  if (verb == "remove") {
    if (args.positional().size() != 2) return Usage("rules remove: give the rule's name");
    if (Status s = library->RemoveRule(args.positional()[1]); !s.ok()) return Fail(s);
    std::cout << "removed rule " << args.positional()[1] << "\n";
    return cli::kExitOk;
  }
  auto rules = library->Rules();
  if (!rules.ok()) return Fail(rules.status());
  if (verb == "list") {
    if (rules->empty()) std::cout << "no rules\n";
    for (const auto& rule : *rules) std::cout << DescribeRule(rule) << "\n";
    return cli::kExitOk;
  }
  if (verb == "explain") {
    ConsultationContext context;
    for (const auto& text : args.Values("context"))
      if (Status s = ParseContext(text, context); !s.ok()) return Fail(s);
    auto models = library->GetAll();
    if (!models.ok()) return Fail(models.status());
    std::cout << Explain(Prioritise(*models, *rules, context));
    return cli::kExitOk;
  }
  return Usage("rules: unknown verb '" + verb + "' (add, list, remove, explain)");
}

Result<std::optional<FileFormat>> FormatOption(const cli::Arguments& args) {
  const auto format = args.Value("format");
  if (!format) return std::optional<FileFormat>();
  if (*format == "text") return std::optional<FileFormat>(FileFormat::kText);
  if (*format == "binary") return std::optional<FileFormat>(FileFormat::kBinary);
  return Status::InvalidArgument("--format must be binary or text");
}

int RunExport(const cli::Arguments& args) {
  auto format = FormatOption(args);
  if (!format.ok()) return Fail(format.status());
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  auto file = library->Export(args.positional());
  if (!file.ok()) return Fail(file.status());
  const auto output = args.Value("output");
  if (!output || *output == "-") {
    std::cout << SerializeLibraryFile(*file, format->value_or(FileFormat::kText));
    return cli::kExitOk;
  }
  if (Status s = WriteLibraryFile(*output, *file, *format); !s.ok()) return Fail(s);
  std::cerr << "augur-library: exported " << file->models_size() << " model(s) and " << file->rules_size()
            << " rule(s) to " << *output << "\n";
  return cli::kExitOk;
}

int RunImport(const cli::Arguments& args) {
  auto format = FormatOption(args);
  if (!format.ok()) return Fail(format.status());
  if (args.positional().size() != 1) return Usage("import: give one file");
  auto file = ReadLibraryFile(args.positional().front(), *format);
  if (!file.ok()) return Fail(file.status());
  const auto mode = args.Has("replace") ? ImportMode::kReplace : ImportMode::kAddOnly;
  if (Status s = WriteLibrary(
          args, [&](Library& library) { return library.Import(*file, mode).WithContext(args.positional().front()); });
      !s.ok())
    return Fail(s);
  std::cout << "imported " << file->models_size() << " model(s) and " << file->rules_size() << " rule(s)\n";
  return cli::kExitOk;
}

int RunVerify(const cli::Arguments& args) {
  auto library = OpenLibrary(args, false);
  if (!library.ok()) return Fail(library.status());
  auto report = library->Verify();
  if (!report.ok()) return Fail(report.status());
  for (const auto& problem : report->problems) std::cout << "problem: " << Printable(problem) << "\n";
  std::cout << report->models_checked << " model(s), " << report->rules_checked << " rule(s) checked: "
            << (report->problems.empty() ? "sound" : std::to_string(report->problems.size()) + " problem(s)") << "\n";
  if (report->damaged)
    std::cout << "the file is damaged and takes no changes. Repair it by saving what is readable into a fresh "
                 "library, then putting that in its place while the service is stopped:\n"
                 "  augur-library export --db "
              << library->path() << " --output saved.binpb\n  augur-library import saved.binpb --db repaired.db\n"
              << "  augur-library verify --db repaired.db\n(if export fails, import your last export instead)\n";
  return report->problems.empty() ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

std::vector<Command> StoreCommands() {
  return {
      {"init", "", "create an empty library (or migrate an old one); nothing is left when it fails", {}, RunInit},
      {"list", "", "list the models", {}, RunList},
      {"show", "NAME", "show one model", {{"json", "", "print the model as JSON"}}, RunShow},
      {"remove", "NAME", "remove a model (not while a rule names it)", {}, RunRemove},
      {"enable", "NAME", "let consultations try a model", {}, RunEnable},
      {"disable", "NAME", "keep consultations from trying a model", {}, RunDisable},
      {"priority", "NAME N", "set a model's priority (higher is tried earlier)", {}, RunPriority},
      {"rules",
       "add NAME ... | list | remove NAME | explain [--context ...]",
       "manage the priority rules and explain the list they give",
       {{"when", "CONDITION", "FEATURE<N (<=, >, >=), tag=TAG or outcome:MODEL=accepted|put_aside|rejected", true},
        {"target", "SELECTOR", "model:NAME, tag:TAG or all"},
        {"effect", "EFFECT", "raise:N, lower:N, exclude or first"},
        {"order", "N", "evaluation order (default 0; ties by name)"},
        {"reason", "TEXT", "why, shown by explain"},
        {"context", "ITEMS", "explain for FEATURE=N,tag=TAG,outcome:MODEL=VERDICT", true}},
       RunRules},
      {"export",
       "[NAME ...] [--output FILE]",
       "write models (all, with the rules) to a file",
       {{"output", "FILE", "the file (default stdout, text); .txtpb is text, others binary"},
        {"format", "binary|text", "override the format the name implies"}},
       RunExport},
      {"import",
       "FILE",
       "add the models and rules of a file, all or nothing",
       {{"replace", "", "replace models and rules of the same name"},
        {"format", "binary|text", "override the format the name implies"}},
       RunImport},
      {"verify",
       "",
       "integrity and foreign-key checks, every model and rule re-validated; how to repair a damaged file",
       {},
       RunVerify},
  };
}

}  // namespace augur::library::tool
