# The inductive-reasoning engine of the thesis (chapters 3-5): recoding, masks,
# behaviour tables, entropy and quality, optimal mask search, forecasting, the alarm
# filter and the model checks. Pure C++ and Eigen: no I/O, no clock, no DDS.
find_package(Threads REQUIRED)

add_library(augur_reasoning
  src/source_model.cpp
  src/recoding.cpp
  src/mask.cpp
  src/behaviour_table.cpp
  src/quality.cpp
  src/mask_search.cpp
  src/forecaster.cpp
  src/alarm_filter.cpp
  src/model_checks.cpp
  src/generative_model.cpp)
add_library(augur::reasoning ALIAS augur_reasoning)
target_include_directories(augur_reasoning PUBLIC include PRIVATE src)
target_link_libraries(augur_reasoning PUBLIC augur::base Eigen3::Eigen PRIVATE Threads::Threads)
