#include "augur/library/model_reading.h"

namespace augur::library {

Result<reasoning::Recoding> ReadingRecoding(const v1::Variable& variable, const reasoning::Recoding& recoding) {
  if (variable.role() != v1::ROLE_INPUT || variable.preprocessing() != v1::PREPROCESSING_RAW)
    return reasoning::WithSaturationLevels(recoding, {});
  const double middle = (recoding.lower_limit() + recoding.upper_limit()) / 2;
  const double half = (recoding.upper_limit() - recoding.lower_limit()) / 2;
  const auto inner = recoding.inner_landmarks();
  AUGUR_ASSIGN_OR_RETURN(auto reach,
                         reasoning::Recoding::Create(recoding.levels(), {inner.begin(), inner.end()},
                                                     middle - kSetPointReach * half, middle + kSetPointReach * half));
  return reasoning::WithSaturationLevels(reach, {});
}

}  // namespace augur::library
