// The rule base that issues priority lists (thesis 5.1): which library models a
// consultation tries, in which order, and why.
//
// Every enabled model starts at its own priority. Rules are applied by ascending
// order, then name; a rule whose conditions all hold changes the models it selects:
// raise or lower the priority, exclude, or try first. The list puts the models tried
// first ahead of the rest, then sorts by priority (higher first) and breaks ties by
// name, so the same library and context always give the same list.
//
// Thread safety: pure functions.
#pragma once

#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "augur/idl/library.pb.h"
#include "augur/status.h"

namespace augur::library {

// What a consultation knows when it asks for the list.
struct ConsultationContext {
  std::map<std::string, double, std::less<>> features;       // e.g. mean_airspeed_ft_s
  std::set<std::string, std::less<>> aircraft_tags;          // e.g. cruise, b747-family
  std::map<std::string, v1::Verdict, std::less<>> outcomes;  // earlier verdicts per model
};

struct RankedModel {
  std::string name;
  int priority;
  bool tried_first;
  std::vector<std::string> reasons;  // how it got its place, in order of application
};

struct PriorityList {
  std::vector<RankedModel> order;     // the models to try, first to last
  std::vector<RankedModel> excluded;  // disabled or excluded by a rule, with the reason
};

// `models` are the library's models (their name, tags, priority and enabled flag are
// read); `rules` need not be sorted.
PriorityList Prioritise(std::span<const v1::Model> models, std::span<const v1::Rule> rules,
                        const ConsultationContext& context);

// The list as text, one line per position with its reasons, Printable: they quote the
// library's names and the rules' reasons, features and tags.
std::string Explain(const PriorityList& list);

// Parses the `--context` syntax: comma-separated items, each FEATURE=NUMBER (a known
// feature, rule_features.h), tag=TAG, or outcome:MODEL=accepted|put_aside|rejected.
Status ParseContext(const std::string& text, ConsultationContext& context);

}  // namespace augur::library
