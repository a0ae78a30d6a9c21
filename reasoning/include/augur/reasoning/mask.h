// Masks and mask candidates (thesis 3.3, 3.4; DESIGN §4).
//
// A mask is a (depth+1) x n_var matrix over a source model: rows are time (the top row
// is the oldest, the bottom row the present), columns are the variables. A negative
// entry is an input sampling variable, the single positive entry (+1) the output, 0 a
// neutral entry. Sampling variables are numbered row-major: the inputs -1, -2, ... and
// then the output. The output sits in the bottom row (it is the state being
// generated), and no input may be another output at that same instant: such a link
// would let forecasting enter an algebraic loop (thesis 3.4).
//
// A mask candidate has the same shape; -1 marks the cells the search may use as inputs,
// +1 the output, 0 the excluded cells.
//
// Thread safety: plain values.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

using MaskMatrix = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct MaskCell {
  int row;     // 0 = the oldest row of the mask
  int column;  // the variable's column in the source model
  friend bool operator==(const MaskCell&, const MaskCell&) = default;
};

class Mask {
 public:
  // Validates shape, numbering (-1..-k row-major, one +1), the output's place and role
  // and the absence of same-instant output-to-output links.
  static Result<Mask> Create(const SourceModel& model, const MaskMatrix& matrix);
  // The same mask from its cells; the inputs are numbered in row-major order.
  static Result<Mask> FromCells(const SourceModel& model, int rows, std::vector<MaskCell> inputs, MaskCell output);

  int rows() const { return rows_; }
  int depth() const { return rows_ - 1; }
  int columns() const { return columns_; }
  // The input sampling variables in their numbering order (row-major).
  std::span<const MaskCell> inputs() const { return inputs_; }
  MaskCell output() const { return output_; }
  // Non-zero entries: inputs plus the output.
  int complexity() const { return static_cast<int>(inputs_.size()) + 1; }
  // Thesis 3.4's d_act: the rows from the first row holding a sampling variable to the
  // bottom row (the actual depth plus one).
  int active_rows() const;
  MaskMatrix matrix() const;
  std::string ToString() const;

  friend bool operator==(const Mask& a, const Mask& b) {
    return a.rows_ == b.rows_ && a.columns_ == b.columns_ && a.inputs_ == b.inputs_ && a.output_ == b.output_;
  }

 private:
  Mask(int rows, int columns, std::vector<MaskCell> inputs, MaskCell output)
      : rows_(rows), columns_(columns), inputs_(std::move(inputs)), output_(output) {}
  int rows_;
  int columns_;
  std::vector<MaskCell> inputs_;
  MaskCell output_;
};

class MaskCandidate {
 public:
  // Entries must be -1, 0 or +1, with the rules of a mask for the output and links.
  static Result<MaskCandidate> Create(const SourceModel& model, const MaskMatrix& matrix);

  int rows() const { return rows_; }
  int depth() const { return rows_ - 1; }
  int columns() const { return columns_; }
  // The cells the search may use, row-major.
  std::span<const MaskCell> allowed_inputs() const { return allowed_; }
  MaskCell output() const { return output_; }
  MaskMatrix matrix() const;

 private:
  MaskCandidate(int rows, int columns, std::vector<MaskCell> allowed, MaskCell output)
      : rows_(rows), columns_(columns), allowed_(std::move(allowed)), output_(output) {}
  int rows_;
  int columns_;
  std::vector<MaskCell> allowed_;
  MaskCell output_;
};

}  // namespace augur::reasoning
