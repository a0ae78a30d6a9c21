// A generative model (thesis 5.3: FMB4 = {mb4, sintb4, fb4}): a source model, the
// sampling interval its masks expect, the recoding of each variable that needs one,
// and one mask per output. What a library entry is, and what the monitor runs.
//
// The constructor validates everything a model's user relies on, so a GenerativeModel
// that exists is usable: the interval is positive, every output has a recoding with
// the variable's number of levels and exactly one mask, every mask fits the source
// model. Inputs without a recoding are taken to hold their levels already (pde and
// ptr of the shaken flight).
//
// Thread safety: an immutable value.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "augur/reasoning/mask.h"
#include "augur/reasoning/recoding.h"
#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

struct VariableRecoding {
  std::string variable;
  Recoding recoding;
};

class GenerativeModel {
 public:
  static Result<GenerativeModel> Create(SourceModel model, double sampling_interval_s,
                                        std::vector<VariableRecoding> recodings, const std::vector<Mask>& masks);

  const SourceModel& source_model() const { return model_; }
  double sampling_interval_s() const { return sampling_interval_s_; }
  // The recoding of a column, or nothing for an input that holds levels already.
  const std::optional<Recoding>& recoding(int column) const { return recodings_[column]; }
  // One mask per output, in output-column order.
  std::span<const Mask> masks() const { return masks_; }

 private:
  GenerativeModel(SourceModel model, double interval, std::vector<std::optional<Recoding>> recodings,
                  std::vector<Mask> masks)
      : model_(std::move(model)),
        sampling_interval_s_(interval),
        recodings_(std::move(recodings)),
        masks_(std::move(masks)) {}

  SourceModel model_;
  double sampling_interval_s_;
  std::vector<std::optional<Recoding>> recodings_;  // per column
  std::vector<Mask> masks_;
};

}  // namespace augur::reasoning
