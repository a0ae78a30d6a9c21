// What a running service knows of its library: the enabled models ready to run, every
// model for the priority rules, the valid rules, and what was skipped and why. The
// service's core works on a snapshot alone (target augur::library_model: no SQLite);
// LibraryReader (library_reader.h) makes snapshots from the SQLite file.
//
// Thread safety: a snapshot is immutable once made and may be shared by any threads.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "augur/idl/library.pb.h"
#include "augur/reasoning/generative_model.h"

namespace augur::library {

struct LoadedModel {
  v1::Model stored;                  // as curated: tags, priority, training evidence, ...
  reasoning::GenerativeModel model;  // what the monitor runs
};

// An enabled model or a rule that failed validation at load, left out of the snapshot.
struct SkippedEntry {
  std::string name;
  std::string reason;  // names the model or rule and the field: "model 'B4': sampling_interval_s must be ..."
};

struct LibrarySnapshot {
  std::int64_t version = 0;                 // increases with every reload
  std::vector<LoadedModel> models;          // the enabled ones that passed validation, by name
  std::vector<v1::Model> all;               // every model, for the priority rules
  std::vector<v1::Rule> rules;              // the valid ones
  std::vector<SkippedEntry> skipped;        // enabled models that failed validation
  std::vector<SkippedEntry> skipped_rules;  // rules that failed validation

  // The enabled, loaded model of that name; nullptr when there is none.
  const LoadedModel* Find(std::string_view name) const {
    for (const auto& m : models)
      if (m.stored.name() == name) return &m;
    return nullptr;
  }
  // The enabled model of that name that failed validation; nullptr when there is none.
  const SkippedEntry* FindSkipped(std::string_view name) const {
    for (const auto& s : skipped)
      if (s.name == name) return &s;
    return nullptr;
  }
};

}  // namespace augur::library
