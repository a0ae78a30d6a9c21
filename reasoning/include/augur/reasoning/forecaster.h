// Forecasting with a generative model's masks (thesis `forecast`, `frc`, `ennustus`;
// DESIGN §4).
//
// The behaviour tables are built from the past data given (sliding each mask over the
// past rows); nothing learned is stored with a model. The forecast of an output for a
// new row is the most frequent output state that followed the row's input state (ties
// to the lowest level), with its conditional probability. An input state never seen
// is the thesis's `manicure` case: a level 1..n drawn from the forecaster's seeded
// generator, probability 1/n, flagged as guessed.
//
// `ennustus` appends the measured row after each forecast (so the tables learn the
// flight as it goes); `frc` appends the forecast row instead. Both are incremental:
// one step is O(masks).
//
// error = forecast − measured; saturation = −1 / 0 / +1 when the measured output is in
// level 0 / 1..n / n+1 (the thesis's `bounds`).
//
// Thread safety: a Forecaster is owned by one thread (steps mutate it).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "augur/reasoning/behaviour_table.h"
#include "augur/reasoning/mask.h"
#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

struct OutputForecast {
  int column;          // the output's column in the source model
  int level;           // forecast state
  double probability;  // p(level | input state), 1/n when guessed
  bool guessed;        // the input state never occurred: an invented state
};

struct EnnustusStep {
  std::vector<OutputForecast> forecasts;  // one per output, in output-column order
  std::vector<int> error;                 // forecast − measured, per output
  std::vector<int> saturation;            // −1 / 0 / +1, per output
};

class Forecaster {
 public:
  // One mask per output of the model (any order); `past` over the model's columns; the
  // seed drives invented states. The past must be at least as long as the deepest mask.
  static Result<Forecaster> Create(const SourceModel& model, std::vector<Mask> masks, QualitativeSeries past,
                                   std::uint64_t seed);

  // Forecasts the outputs of a new row whose inputs are given (`row` has one value per
  // column; its output columns are not read). Does not change the past, but an
  // invented state consumes a random draw.
  Result<std::vector<OutputForecast>> Forecast(std::span<const int> row);

  // `ennustus` step: forecast the measured row's outputs, compare, then append it.
  Result<EnnustusStep> Ennustus(std::span<const int> measured_row);

  // `frc` step: forecast, then append the row with the forecast outputs.
  Result<std::vector<OutputForecast>> Frc(std::span<const int> input_row);

  const QualitativeSeries& past() const { return past_; }

 private:
  Forecaster(const SourceModel& model, std::vector<BehaviourTable> tables, QualitativeSeries past, std::uint64_t seed);
  Status CheckRow(std::span<const int> row, bool outputs_too) const;
  Status AppendRow(std::span<const int> row);
  std::uint64_t NextRandom();

  std::vector<int> output_levels_;      // per table: regular levels of its output
  std::vector<bool> is_output_;         // per column
  std::vector<BehaviourTable> tables_;  // in output-column order
  QualitativeSeries past_;
  std::uint64_t random_state_;
  std::vector<int> scratch_row_;
};

// Batch forms over whole matrices, as the thesis prints them (rows = instants,
// columns = outputs in column order).
struct ForecastRun {
  Eigen::MatrixXi forecast;
  Eigen::MatrixXd probability;
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> guessed;
  Eigen::MatrixXi error;       // ennustus only: forecast − measured
  Eigen::MatrixXi saturation;  // ennustus only: the `bounds` matrix
};

// Thesis `ennustus(past, future, mask, nl)`: `future` holds the inputs and the measured
// outputs of the instants to forecast.
Result<ForecastRun> Ennustus(const SourceModel& model, const QualitativeSeries& past, const QualitativeSeries& future,
                             std::vector<Mask> masks, std::uint64_t seed);

// Thesis `frc(past, inpt, m1, m2, m3, nl)`: only the input columns of `future` are read.
Result<ForecastRun> Frc(const SourceModel& model, const QualitativeSeries& past, const QualitativeSeries& future,
                        std::vector<Mask> masks, std::uint64_t seed);

}  // namespace augur::reasoning
