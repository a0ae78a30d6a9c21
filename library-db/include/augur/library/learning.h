// Learning generative models (thesis 4.3-4.4, 5.3-5.5): the optimal mask analysis of a
// recording, and a library model learned from a recording pair or straight from a plant
// scenario.
//
// The analysis reads the requested fields of a recording; a field whose values are
// already levels (integers 0..n+1, like pde and ptr of a shaken flight) is used as it
// is, every other one is recoded into n equal-frequency levels (`rekode`), after its
// mean is removed when `deviation` is set. Each output then gets the `omhis` candidate
// of the given depth and an exhaustive search up to the given complexity.
//
// Thread safety: reentrant; a search uses `workers` threads of its own.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "augur/idl/library.pb.h"
#include "augur/plant/flight.h"
#include "augur/reasoning/mask_search.h"
#include "augur/reasoning/recoding.h"
#include "augur/recording.h"
#include "augur/status.h"

namespace augur::library {

// The thesis's variables, read as a publisher can send them: the pilot's inputs as the
// trims their pulses step (DETRIM = DEZ + (PDE - 2)·DDE, one value per level, so they
// recode into the thesis's pde and ptr levels without the publisher knowing them) and
// the outputs of thesis 5.5.
inline const std::vector<std::string> kThesisInputs = {"elevator_trim_rad", "thrust_trim_lbf"};
inline const std::vector<std::string> kThesisOutputs = {"lift_lbf", "airspeed_ft_s", "flight_path_rad"};

struct AnalysisRequest {
  std::vector<std::string> inputs;   // recording fields, e.g. elevator_trim_rad, or pde
  std::vector<std::string> outputs;  // e.g. lift_lbf, airspeed_ft_s, flight_path_rad
  bool deviation = false;            // remove each recoded field's mean first (thesis 5.2)
  int levels = 3;
  int max_complexity = 5;
  int depth = 2;
  reasoning::QualityMeasure quality = reasoning::QualityMeasure::kTableComplexity;
  int workers = 2;
};

struct AnalysedVariable {
  std::string field;
  bool already_levels;                          // used as it is
  std::optional<reasoning::Recoding> recoding;  // rekode's, for the others
  // Whether `mean` is removed: with `deviation` set, for every recoded column but a set
  // point (one value per level, as a trim the pilot's pulses step), whose levels are
  // its values.
  bool deviation = false;
  double mean = 0.0;
};

struct AnalysedOutput {
  std::string field;
  reasoning::MaskSearchResult search;
};

struct Analysis {
  reasoning::SourceModel source;  // variables named by their fields, inputs first
  std::vector<AnalysedVariable> variables;
  reasoning::QualitativeSeries series;
  std::vector<AnalysedOutput> outputs;
  std::vector<std::string> warnings;  // e.g. the data-size rule of eq. 4.1
};

Result<Analysis> Analyze(const RecordingTable& recording, const AnalysisRequest& request);

// The documented --json form: {"landmarks": {VAR: [..]}, "outputs": {VAR: {"optimal":
// MASK, "runner_up": MASK, "history": [{"complexity", "mask", "hm", "hr", "q"}]}}}.
std::string AnalysisJson(const Analysis& analysis);
std::string AnalysisText(const Analysis& analysis);

// What to learn and how to describe it.
struct LearnRequest {
  std::string name;
  std::string description;
  AnalysisRequest analysis;    // deviation is forced on (thesis 5.2)
  double sampling_interval_s;  // the interval of the recordings' rows
  v1::Provenance provenance;   // filled in further by the learner
  std::vector<std::string> tags;
};

using Progress = std::function<void(std::string_view)>;

// Masks and inner landmarks from the shaken flight, outer limits from the normal
// flight (its deviations' extremes), training counts and normal level counts for
// consultation. Both recordings hold one row per sampling interval.
Result<v1::Model> LearnFromRecordings(const RecordingTable& shaken, const RecordingTable& normal,
                                      const LearnRequest& request, const Progress& progress = {});

struct ScenarioLearnRequest {
  LearnRequest learn;                               // sampling_interval_s <= 0: use the plant's suggestion
  plant::AircraftParameters aircraft;               // the aircraft before the accident (B4)
  std::optional<plant::AircraftParameters> broken;  // the condition to learn, if not B4 itself
  std::uint64_t seed = 555;
  double h_max_s = 0.1;
  // The sensor profile (plant/sensors.h: a shipped name or a file) the sensed counts are
  // measured through; "exact": the model gets none.
  std::string sensors = "typical";
};

// Thesis 5.3-5.5: a shaken flight (INPT=2) at the model's own interval (for a broken
// model the accident at 10 intervals and the first 100 records discarded), 2501 rows;
// the outer limits from an INPT=4 flight flown at CINT=1 (or the largest step below
// 1 s that divides a non-integer interval) and sampled every interval. The sensed
// counts: the shaken flight flown again at the normal flight's CINT, both through the
// request's sensors, each row the mean of its interval's samples, as a watch reads a
// noisy feed (the shaken flight's pulses then fall on whole seconds, not on its rows,
// as a real pilot's do).
Result<v1::Model> LearnFromScenario(const ScenarioLearnRequest& request, const Progress& progress = {});

// The library of thesis 5.5 learned from the plant: B4, B747, B5, B13, B14 at the
// thesis's sampling intervals (6, 11, 19, 16, 12 s; 5.6 prints 15 s for B13, but its
// printed masks are optimal only at 16 s), or at the linearization's with
// `derive_intervals`.
struct ThesisLibraryRequest {
  AnalysisRequest analysis;  // inputs and outputs default to the thesis's
  std::uint64_t seed = 555;
  bool derive_intervals = false;
  std::string tool_version = "augur 0.1.0";
  std::string sensors = "typical";  // as ScenarioLearnRequest::sensors
};
Result<std::vector<v1::Model>> LearnThesisLibrary(const ThesisLibraryRequest& request,
                                                  const std::function<Progress(const std::string&)>& progress_for = {});

// The interval the plant's linearization suggests: at t = 0, or after the accident.
Result<double> SuggestedSamplingInterval(const plant::AircraftParameters& aircraft,
                                         const std::optional<plant::AircraftParameters>& broken);

}  // namespace augur::library
