// Flights of the plant and the thesis's library, for the monitor's tests.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "augur/library/learning.h"
#include "augur/library/model_validation.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/service/telemetry.h"
#include "augur/telemetry_channels.h"

namespace augur::service::testing {

inline TelemetrySample ToSample(const plant::Record& r) {
  TelemetrySample s;
  s.time_s = r.t_s;
  CopyTelemetryChannels(r, s);
  return s;
}

inline std::vector<TelemetrySample> Fly(const plant::Scenario& scenario) {
  auto records = plant::Simulate(scenario);
  EXPECT_TRUE(records.ok()) << records.status().message();
  std::vector<TelemetrySample> samples;
  if (records.ok())
    for (const auto& r : *records) samples.push_back(ToSample(r));
  return samples;
}

// Thesis 5.7: a normal flight (INPT=4, CINT=1 s) broken at once (TBREAK=1 s), from
// 1000 s on, when the transients are long over; 4500 s of it.
inline std::vector<TelemetrySample> PostAccidentSamples(const std::string& broken, double seed) {
  plant::Scenario s;
  s.broken = *plant::LoadAircraft(broken);
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.accident_time_s = 1;
  s.settings.duration_s = 5500;
  s.settings.seed = seed;
  auto samples = Fly(s);
  samples.erase(samples.begin(), samples.begin() + 1000);
  return samples;
}

// The thesis's library learned from the plant (thesis 5.5), with `inputs` (default:
// the trims).
inline library::LibrarySnapshot LearnLibrary(std::vector<std::string> inputs = {}) {
  library::LibrarySnapshot s;
  library::ThesisLibraryRequest request;
  request.analysis.inputs = std::move(inputs);
  auto models = library::LearnThesisLibrary(request);
  EXPECT_TRUE(models.ok()) << models.status().message();
  for (const auto& model : *models) {
    s.all.push_back(model);
    s.models.push_back({model, *library::ToGenerativeModel(model)});
  }
  return s;
}

// The thesis's library, learned once per test program.
inline const library::LibrarySnapshot& LearnedLibrary() {
  static const library::LibrarySnapshot snapshot = LearnLibrary();
  return snapshot;
}

// The learned library with only B4 enabled: every accident is outside it.
inline std::shared_ptr<const library::LibrarySnapshot> OnlyB4() {
  static const auto library = [] {
    library::LibrarySnapshot s = LearnedLibrary();
    for (auto& model : s.all) model.set_enabled(model.name() == "B4");
    std::erase_if(s.models, [](const library::LoadedModel& m) { return m.stored.name() != "B4"; });
    return std::make_shared<const library::LibrarySnapshot>(std::move(s));
  }();
  return library;
}

// B4 in normal flight (INPT=4, CINT=1 s), broken into `broken` at `accident_s` if
// given; samples on whole seconds 0..duration_s. Flights are cached per program.
inline const std::vector<TelemetrySample>& Flight(const std::string& broken, double accident_s, double duration_s) {
  static std::map<std::tuple<std::string, double, double>, std::vector<TelemetrySample>> cache;
  auto& samples = cache[{broken, accident_s, duration_s}];
  if (samples.empty()) {
    plant::Scenario s;
    if (!broken.empty()) s.broken = *plant::LoadAircraft(broken);
    s.settings.driving_function = 4;
    s.settings.communication_interval_s = 1;
    s.settings.accident_time_s = broken.empty() ? 1e9 : accident_s;
    s.settings.duration_s = duration_s;
    samples = Fly(s);
  }
  return samples;
}

}  // namespace augur::service::testing
