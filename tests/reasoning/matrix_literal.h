// Writing the thesis's printed matrices in tests: M({{-1, 0}, {0, +1}}), and the
// thesis's source models.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <string>

#include "augur/reasoning/mask.h"

namespace augur::reasoning::test_support {

template <class Matrix = MaskMatrix>
Matrix M(std::initializer_list<std::initializer_list<typename Matrix::Scalar>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index r = 0;
  for (const auto& row : rows) {
    Eigen::Index c = 0;
    for (auto v : row) m(r, c++) = v;
    ++r;
  }
  return m;
}

// Thesis 4.2: S_old = {pde ptr l d γ}; thesis 5.3: S_new = {pde ptr l v γ} with
// `second_output` = "v". Two inputs, three outputs, three levels each.
inline SourceModel ThesisSourceModel(const std::string& second_output = "d") {
  return *SourceModel::Create({{"pde", Role::kInput, 3},
                               {"ptr", Role::kInput, 3},
                               {"l", Role::kOutput, 3},
                               {second_output, Role::kOutput, 3},
                               {"gamma", Role::kOutput, 3}});
}

}  // namespace augur::reasoning::test_support
