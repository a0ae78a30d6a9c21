// Optimal mask analysis (thesis 3.4 `optmask`, 4.4 `omhis`; DESIGN §4).
//
// For a mask candidate, every mask made of the output and 1..max_complexity-1 of the
// candidate's allowed input cells is evaluated on the data model; the result is the
// optimum (highest Q), the runner-up (second highest Q over every mask evaluated), and
// the mask history (the best mask of each complexity 2..max, with H_m, H_r and Q).
//
// Ties are deterministic: equal Q (to 1e-12 relative) goes to the lower complexity and
// then to the first mask in row-major order (the mask whose sorted cell list is
// lexicographically first), whatever the number of worker threads.
//
// Cost: (masks) x (rows - depth) row visits. Each mask's input state is a mixed-radix
// integer built from its parent mask's (one digit added per depth-first step), counts
// go to a flat array, entropy comes from a table of n·log2 n; nothing is allocated per
// mask.
//
// Thread safety: reentrant; a search with workers > 1 starts that many std::threads and
// joins them before it returns.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "augur/reasoning/mask.h"
#include "augur/reasoning/quality.h"
#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

struct SearchOptions {
  int max_complexity = 5;  // thesis: 5 (at most four inputs per output)
  QualityMeasure measure = QualityMeasure::kTableComplexity;
  int workers = 1;  // threads; results do not depend on it
};

struct RankedMask {
  Mask mask;
  MaskQuality quality;
};

struct MaskSearchResult {
  RankedMask optimum;
  std::optional<RankedMask> runner_up;  // the second best mask overall
  std::vector<RankedMask> history;      // best per complexity, 2..max_complexity
  std::int64_t masks_evaluated = 0;
  std::int64_t row_visits = 0;
  std::optional<std::string> data_size_warning;  // eq. 4.1
};

// The thesis's `omhis` candidates: one per output, (depth+1) rows, every upper cell and
// the inputs' present cells allowed, the other outputs' present cells excluded (thesis
// 4.4: 5 variables and depth 2 give 12 allowed inputs).
Result<std::vector<MaskCandidate>> OmhisCandidates(const SourceModel& model, int depth = 2);

// The number of masks the search evaluates: Σ_{k=1}^{max_complexity-1} C(allowed, k).
std::int64_t MasksInSearch(const MaskCandidate& candidate, int max_complexity);

Result<MaskSearchResult> SearchOptimalMask(const SourceModel& model, const QualitativeSeries& series,
                                           const MaskCandidate& candidate, const SearchOptions& options = {});

// One search per candidate, sharing the worker threads; results in candidate order.
Result<std::vector<MaskSearchResult>> SearchOptimalMasks(const SourceModel& model, const QualitativeSeries& series,
                                                         std::span<const MaskCandidate> candidates,
                                                         const SearchOptions& options = {});

}  // namespace augur::reasoning
