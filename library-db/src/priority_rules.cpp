#include "augur/library/priority_rules.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "augur/library/rule_features.h"
#include "augur/number_text.h"
#include "augur/printable.h"

namespace augur::library {
namespace {

const char* ComparisonText(v1::Comparison c) {
  switch (c) {
    case v1::COMPARISON_LESS: return "<";
    case v1::COMPARISON_LESS_EQUAL: return "<=";
    case v1::COMPARISON_GREATER: return ">";
    case v1::COMPARISON_GREATER_EQUAL: return ">=";
    default: return "?";
  }
}

std::string VerdictText(v1::Verdict v) {
  switch (v) {
    case v1::VERDICT_ACCEPTED: return "accepted";
    case v1::VERDICT_PUT_ASIDE: return "put aside";
    case v1::VERDICT_REJECTED: return "rejected";
    default: return "unspecified";
  }
}

// Whether a clause holds, and in words why it does.
bool Holds(const v1::Clause& clause, const ConsultationContext& context, std::string& because) {
  switch (clause.test_case()) {
    case v1::Clause::kFeature: {
      const auto& test = clause.feature();
      const auto it = context.features.find(test.feature());
      if (it == context.features.end()) return false;
      const double x = it->second, v = test.value();
      bool holds = false;
      switch (test.comparison()) {
        case v1::COMPARISON_LESS: holds = x < v; break;
        case v1::COMPARISON_LESS_EQUAL: holds = x <= v; break;
        case v1::COMPARISON_GREATER: holds = x > v; break;
        case v1::COMPARISON_GREATER_EQUAL: holds = x >= v; break;
        default: holds = false;
      }
      because =
          test.feature() + " " + FormatNumber(x) + " " + ComparisonText(test.comparison()) + " " + FormatNumber(v);
      return holds;
    }
    case v1::Clause::kAircraftTag:
      because = "the aircraft is tagged " + clause.aircraft_tag();
      return context.aircraft_tags.count(clause.aircraft_tag()) > 0;
    case v1::Clause::kOutcome: {
      const auto it = context.outcomes.find(clause.outcome().model());
      because = clause.outcome().model() + " was " + VerdictText(clause.outcome().verdict());
      return it != context.outcomes.end() && it->second == clause.outcome().verdict();
    }
    default: return false;
  }
}

bool Selects(const v1::Selector& target, const v1::Model& model) {
  switch (target.select_case()) {
    case v1::Selector::kModel: return target.model() == model.name();
    case v1::Selector::kTag:
      return std::find(model.tags().begin(), model.tags().end(), target.tag()) != model.tags().end();
    case v1::Selector::kAll: return target.all();
    default: return false;
  }
}

}  // namespace

PriorityList Prioritise(std::span<const v1::Model> models, std::span<const v1::Rule> rules,
                        const ConsultationContext& context) {
  struct Entry {
    const v1::Model* model;
    RankedModel ranked;
    bool excluded;
  };
  std::vector<Entry> entries;
  PriorityList list;
  for (const auto& model : models) {
    RankedModel ranked{model.name(), model.priority(), false, {"library priority " + std::to_string(model.priority())}};
    if (!model.enabled()) {
      ranked.reasons.emplace_back("disabled");
      list.excluded.push_back(std::move(ranked));
      continue;
    }
    entries.push_back({&model, std::move(ranked), false});
  }

  std::vector<const v1::Rule*> ordered;
  for (const auto& rule : rules) ordered.push_back(&rule);
  std::sort(ordered.begin(), ordered.end(), [](const v1::Rule* a, const v1::Rule* b) {
    return a->order() != b->order() ? a->order() < b->order() : a->name() < b->name();
  });

  for (const v1::Rule* rule : ordered) {
    std::string because;
    bool holds = true;
    for (const auto& clause : rule->conditions()) {
      std::string why;
      if (!Holds(clause, context, why)) {
        holds = false;
        break;
      }
      because += (because.empty() ? "" : " and ") + why;
    }
    if (!holds) continue;
    const std::string cause = "rule '" + rule->name() + "'" + (because.empty() ? "" : " (" + because + ")") +
                              (rule->reason().empty() ? "" : ": " + rule->reason());
    for (auto& entry : entries) {
      if (entry.excluded || !Selects(rule->target(), *entry.model)) continue;
      RankedModel& r = entry.ranked;
      switch (rule->effect().change_case()) {
        case v1::Effect::kRaise:
          r.priority += rule->effect().raise();
          r.reasons.push_back(cause + " raises by " + std::to_string(rule->effect().raise()));
          break;
        case v1::Effect::kLower:
          r.priority -= rule->effect().lower();
          r.reasons.push_back(cause + " lowers by " + std::to_string(rule->effect().lower()));
          break;
        case v1::Effect::kExclude:
          entry.excluded = true;
          r.reasons.push_back(cause + " excludes it");
          break;
        case v1::Effect::kTryFirst:
          r.tried_first = true;
          r.reasons.push_back(cause + " tries it first");
          break;
        default: break;
      }
    }
  }

  for (auto& entry : entries) (entry.excluded ? list.excluded : list.order).push_back(std::move(entry.ranked));
  std::sort(list.order.begin(), list.order.end(), [](const RankedModel& a, const RankedModel& b) {
    if (a.tried_first != b.tried_first) return a.tried_first;
    if (a.priority != b.priority) return a.priority > b.priority;
    return a.name < b.name;
  });
  for (std::size_t i = 1; i < list.order.size(); ++i) {
    const RankedModel& before = list.order[i - 1];
    RankedModel& here = list.order[i];
    if (before.priority == here.priority && before.tried_first == here.tried_first)
      here.reasons.push_back("tied with " + before.name + " at priority " + std::to_string(here.priority) +
                             ": after it by name");
  }
  return list;
}

std::string Explain(const PriorityList& list) {
  std::ostringstream out;
  int position = 0;
  for (const auto& r : list.order) {
    out << ++position << ". " << Printable(r.name) << "  priority " << r.priority
        << (r.tried_first ? ", tried first" : "") << "\n";
    for (const auto& reason : r.reasons) out << "     " << Printable(reason) << "\n";
  }
  if (list.order.empty()) out << "no model to try\n";
  for (const auto& r : list.excluded) {
    out << "-  " << Printable(r.name) << "  not tried\n";
    for (const auto& reason : r.reasons) out << "     " << Printable(reason) << "\n";
  }
  return out.str();
}

Status ParseContext(const std::string& text, ConsultationContext& context) {
  std::istringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      return Status::InvalidArgument("context item '" + item + "' is not NAME=VALUE");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    if (name == "tag") {
      context.aircraft_tags.insert(value);
    } else if (name.starts_with("outcome:")) {
      const std::string model = name.substr(8);
      if (value == "accepted")
        context.outcomes[model] = v1::VERDICT_ACCEPTED;
      else if (value == "put_aside")
        context.outcomes[model] = v1::VERDICT_PUT_ASIDE;
      else if (value == "rejected")
        context.outcomes[model] = v1::VERDICT_REJECTED;
      else
        return Status::InvalidArgument("context item '" + item +
                                       "': the verdict must be accepted, put_aside or rejected");
    } else {
      if (Status known = CheckRuleFeature(name); !known.ok())
        return Status::InvalidArgument("context item '" + item + "': " + known.message());
      double number = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
      if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number))
        return Status::InvalidArgument("context item '" + item + "': '" + value + "' is not a finite number");
      context.features[name] = number;
    }
  }
  return Status::Ok();
}

}  // namespace augur::library
