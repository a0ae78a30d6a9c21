// Recoding: how a number becomes a level (thesis 4.3 and 5.6, DESIGN §4).
//
// A Recoding of one variable into n levels is the SAPS-II 'domain' from-matrix:
// level j covers [lo_j, hi_j] with hi_j = lo_{j+1}; a value on a shared boundary goes
// to the lower level. It is stored as the n-1 inner landmarks plus the two outer
// limits. With saturation levels (thesis `fadjust`) a value below the lower outer
// limit is level 0 and one above the upper outer limit is level n+1; without them such
// a value is an error, as SAPS-II's `recode` did not recognise it.
//
// Thread safety: plain values and pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

// One row of a from-matrix: the closed range of a level.
struct LevelRange {
  double low;
  double high;
};

class Recoding {
 public:
  // `inner_landmarks` has levels-1 strictly increasing finite values; the outer limits
  // are finite with lower <= first inner landmark and upper >= last one.
  static Result<Recoding> Create(int levels, std::vector<double> inner_landmarks, double lower_limit,
                                 double upper_limit);

  int levels() const { return levels_; }
  std::span<const double> inner_landmarks() const { return inner_; }
  double lower_limit() const { return lower_; }
  double upper_limit() const { return upper_; }
  bool has_saturation_levels() const { return saturation_.has_value(); }

  // The level of one value: 1..n, or 0 / n+1 with saturation levels. NaN, and values
  // outside the outer limits without saturation levels, are errors.
  Result<int> LevelOf(double value) const;
  Result<std::vector<Level>> Recode(std::span<const double> values) const;

  // The from-matrix rows, levels 1..n, or 0..n+1 with saturation levels (the thesis
  // prints the adjusted ones in 5.7: level 0 is [min(data, lower), lower]).
  std::vector<LevelRange> from_matrix() const;

 private:
  friend Result<Recoding> WithSaturationLevels(const Recoding&, std::span<const double>);
  struct Saturation {
    double data_min;  // min(data, lower limit)
    double data_max;  // max(data, upper limit)
  };
  Recoding(int levels, std::vector<double> inner, double lower, double upper)
      : levels_(levels), inner_(std::move(inner)), lower_(lower), upper_(upper) {}

  int levels_;
  std::vector<double> inner_;
  double lower_;
  double upper_;
  std::optional<Saturation> saturation_;
};

// Thesis `rekode`, generalised to n levels: equal-frequency landmarks. The column is
// sorted (d, 1-based); landmark k of n-1 is 0.5·(d(r(kN/n)) + d(r(kN/n)+1)) with r
// rounding half away from zero, exactly the thesis's formula for n = 3; the outer limits
// are the minimum and maximum. Needs at least n finite values; values so tied that two
// landmarks coincide are an error (the levels would not be increasing).
Result<Recoding> Rekode(std::span<const double> values, int levels = 3);

// The recoding of a column of few values, such as a trim that takes one value per
// pilot level: when it holds exactly `levels` distinct finite values, the landmarks
// are the midpoints between them, so that each value is a level of its own whatever
// its share of the rows (Rekode puts a landmark on a value that holds more than a
// level's share, which then shares a level with its neighbour). Nothing for any other
// column.
std::optional<Recoding> RecodingOfFewValues(std::span<const double> values, int levels = 3);

// Thesis `fadjust`: the same landmarks with saturation levels 0 and n+1 around the
// outer limits, adjusted to `data` (whose extremes define how wide the printed extra
// levels are; a value equal to an outer limit stays in level 1 or n).
Result<Recoding> WithSaturationLevels(const Recoding& recoding, std::span<const double> data);

// The thesis 5.2/5.3 normalisation: each value minus the mean of the first
// `mean_rows` values (all of them when mean_rows is absent; 5.6 uses the 1000 rows
// before the accident).
struct Deviations {
  double mean;
  std::vector<double> values;
};
Result<Deviations> DeviationsFromMean(std::span<const double> values, std::optional<int> mean_rows = std::nullopt);

// A column that already holds levels (pde and ptr of the shaken flight are 1..3 as
// numbers): each value must be an integer in 0..levels+1.
Result<std::vector<Level>> LevelsFromNumbers(std::span<const double> values, int levels);

// Eq. 4.1: the suggested number of recordings, 5·∏ levels of the sampling variables.
std::int64_t SuggestedRecordings(std::span<const int> sampling_variable_levels);
// The eq. 4.1 warning, or nothing when `rows` is enough.
std::optional<std::string> DataSizeWarning(std::int64_t rows, std::span<const int> sampling_variable_levels);

}  // namespace augur::reasoning
