// Entropy and quality of a mask (thesis 3.4, DESIGN §4).
//
//   H_m = Σ_i p(i)·H_i = H(I,O) − H(I)     (eqs. 3.1, 3.2; frequencies as probabilities, log2)
//   H_r = 1 − H_m / log2(levels of the output)   (eq. 3.3)
//   Q   = H_r / C_m                           (eq. 3.5)
//
// C_m has two forms. The section 4.4 tables and the thesis's mask ranking follow the
// table form C_m = n_var·n_compl/d_max; formula 3.4 as printed, n_var·d_act·n_compl/d_max,
// reproduces neither, but its worked example (10.667) is kept. The later FIR
// observation-ratio form replaces 1/C_m by the observation ratio
// OR = (5·n_5x + 4·n_4x + 3·n_3x + 2·n_2x + n_1x) / (5·n_legal), n_kx being the number of
// input states seen k times (5 or more for n_5x) and n_legal the number of possible
// input states: Q = H_r·OR.
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>
#include <span>

#include "augur/reasoning/behaviour_table.h"
#include "augur/status.h"

namespace augur::reasoning {

enum class QualityMeasure {
  kTableComplexity,   // C_m = n_var·n_compl/d_max, the default (reproduces 4.4)
  kFormula34,         // C_m = n_var·d_act·n_compl/d_max, eq. 3.4 as printed
  kObservationRatio,  // Q = H_r·OR
};

struct MaskShape {
  int n_var;           // variables of the source model
  int n_compl;         // non-zero entries of the mask (inputs + output)
  int active_rows;     // d_act: actual depth + 1
  int candidate_rows;  // d_max: the candidate's depth + 1
};

double ComplexityWeight(QualityMeasure measure, const MaskShape& shape);

double NormalizedEntropyReduction(double h_m, int output_levels);

struct MaskQuality {
  double h_m;                // bits
  double h_r;                // 0..1
  double complexity_weight;  // C_m of the measure (1/OR for the observation-ratio form)
  double q;
};

// Q of a mask from its entropy and, for the observation-ratio form, its OR.
MaskQuality QualityOf(QualityMeasure measure, const MaskShape& shape, double h_m, int output_levels,
                      double observation_ratio);

// H_m of a behaviour table; 0 for a table without windows.
double MaskEntropy(const BehaviourTable& table);

// OR from how many times each input state was seen.
double ObservationRatio(std::span<const std::uint32_t> input_state_counts, double legal_states);

// H_m, H_r, C_m and Q of a mask over a series, for a candidate of `candidate_rows` rows.
Result<MaskQuality> EvaluateMask(const Mask& mask, const QualitativeSeries& series, int candidate_rows,
                                 QualityMeasure measure = QualityMeasure::kTableComplexity);

}  // namespace augur::reasoning
