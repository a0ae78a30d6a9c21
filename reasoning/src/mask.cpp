#include "augur/reasoning/mask.h"

#include <algorithm>

namespace augur::reasoning {
namespace {

std::string Cell(int row, int column) {
  return "(" + std::to_string(row + 1) + ", " + std::to_string(column + 1) + ")";
}

// The rules masks and candidates share: the shape, one output in the bottom row on an
// output variable, and no input on another output's present cell.
Status CheckLayout(const SourceModel& model, const MaskMatrix& m, std::string_view what) {
  if (m.rows() < 1 || m.cols() != model.size())
    return Status::InvalidArgument(std::string(what) + " has the wrong shape: " + std::to_string(m.rows()) + "x" +
                                   std::to_string(m.cols()) + ", expected (depth+1) x " + std::to_string(model.size()));
  int outputs = 0;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) {
      if (m(r, c) <= 0) continue;
      ++outputs;
      if (m(r, c) != 1)
        return Status::InvalidArgument(std::string(what) + ": the output at " + Cell(r, c) +
                                       " must be +1 (single-output masks)");
      if (r != m.rows() - 1)
        return Status::InvalidArgument(std::string(what) + ": the output at " + Cell(r, c) +
                                       " is not in the bottom row (the present)");
      if (!model.is_output(c))
        return Status::InvalidArgument(std::string(what) + ": the output at " + Cell(r, c) + " is on '" +
                                       model.variable(c).name + "', an input variable");
    }
  }
  if (outputs != 1)
    return Status::InvalidArgument(std::string(what) + " must have exactly one output (+1), has " +
                                   std::to_string(outputs));
  const int bottom = static_cast<int>(m.rows()) - 1;
  for (int c = 0; c < m.cols(); ++c)
    if (m(bottom, c) < 0 && model.is_output(c))
      return Status::InvalidArgument(std::string(what) + ": output-to-output link at the same instant: '" +
                                     model.variable(c).name + "' at " + Cell(bottom, c) +
                                     " is an input of the present row");
  return Status::Ok();
}

MaskCell OutputOf(const MaskMatrix& m) {
  const int bottom = static_cast<int>(m.rows()) - 1;
  for (int c = 0; c < m.cols(); ++c)
    if (m(bottom, c) > 0) return {bottom, c};
  return {bottom, 0};  // unreachable after CheckLayout
}

}  // namespace

Result<Mask> Mask::Create(const SourceModel& model, const MaskMatrix& matrix) {
  AUGUR_RETURN_IF_ERROR(CheckLayout(model, matrix, "mask"));
  std::vector<MaskCell> inputs;
  for (int r = 0; r < matrix.rows(); ++r) {
    for (int c = 0; c < matrix.cols(); ++c) {
      if (matrix(r, c) >= 0) continue;
      const int expected = -static_cast<int>(inputs.size()) - 1;
      if (matrix(r, c) != expected)
        return Status::InvalidArgument("mask: input at " + Cell(r, c) + " is numbered " + std::to_string(matrix(r, c)) +
                                       ", expected " + std::to_string(expected) + " (row-major numbering)");
      inputs.push_back({r, c});
    }
  }
  return Mask(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), std::move(inputs), OutputOf(matrix));
}

Result<Mask> Mask::FromCells(const SourceModel& model, int rows, std::vector<MaskCell> inputs, MaskCell output) {
  if (rows < 1) return Status::InvalidArgument("mask has the wrong shape: no rows");
  MaskMatrix m = MaskMatrix::Zero(rows, model.size());
  auto inside = [&](MaskCell cell) {
    return cell.row >= 0 && cell.row < rows && cell.column >= 0 && cell.column < model.size();
  };
  if (!inside(output)) return Status::InvalidArgument("mask: the output cell is outside the mask");
  m(output.row, output.column) = 1;
  std::sort(inputs.begin(), inputs.end(),
            [](MaskCell a, MaskCell b) { return a.row != b.row ? a.row < b.row : a.column < b.column; });
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    if (!inside(inputs[k]))
      return Status::InvalidArgument("mask: input cell " + Cell(inputs[k].row, inputs[k].column) +
                                     " is outside the mask");
    if (m(inputs[k].row, inputs[k].column) != 0)
      return Status::InvalidArgument("mask: cell " + Cell(inputs[k].row, inputs[k].column) + " is used twice");
    m(inputs[k].row, inputs[k].column) = -static_cast<int>(k) - 1;
  }
  return Create(model, m);
}

int Mask::active_rows() const {
  int first = output_.row;
  for (const auto& cell : inputs_) first = std::min(first, cell.row);
  return rows_ - first;
}

MaskMatrix Mask::matrix() const {
  MaskMatrix m = MaskMatrix::Zero(rows_, columns_);
  for (std::size_t k = 0; k < inputs_.size(); ++k) m(inputs_[k].row, inputs_[k].column) = -static_cast<int>(k) - 1;
  m(output_.row, output_.column) = 1;
  return m;
}

std::string Mask::ToString() const {
  const MaskMatrix m = matrix();
  std::string out;
  for (int r = 0; r < rows_; ++r) {
    out += r == 0 ? "[" : " ";
    for (int c = 0; c < columns_; ++c) {
      const std::string v = (m(r, c) > 0 ? "+" : "") + std::to_string(m(r, c));
      out += std::string(3 - std::min<std::size_t>(3, v.size()), ' ') + v;
    }
    out += r + 1 == rows_ ? "]" : ";\n";
  }
  return out;
}

Result<MaskCandidate> MaskCandidate::Create(const SourceModel& model, const MaskMatrix& matrix) {
  AUGUR_RETURN_IF_ERROR(CheckLayout(model, matrix, "mask candidate"));
  std::vector<MaskCell> allowed;
  for (int r = 0; r < matrix.rows(); ++r) {
    for (int c = 0; c < matrix.cols(); ++c) {
      if (matrix(r, c) >= 0) continue;
      if (matrix(r, c) != -1)
        return Status::InvalidArgument("mask candidate: entry " + std::to_string(matrix(r, c)) + " at " + Cell(r, c) +
                                       "; candidates use -1, 0 and +1");
      allowed.push_back({r, c});
    }
  }
  return MaskCandidate(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), std::move(allowed),
                       OutputOf(matrix));
}

MaskMatrix MaskCandidate::matrix() const {
  MaskMatrix m = MaskMatrix::Zero(rows_, columns_);
  for (const auto& cell : allowed_) m(cell.row, cell.column) = -1;
  m(output_.row, output_.column) = 1;
  return m;
}

}  // namespace augur::reasoning
