// How the monitor reads a stored variable's values into levels: its recoding (landmarks
// and outer limits) with the saturation levels 0 and n+1 (thesis `fadjust`: values
// beyond the outer limits are saturated, not errors). The service's ModelReader reads
// telemetry with it, and the learner counts the sensed tables with it, so both read alike.
//
// An input recoded by its value (PREPROCESSING_RAW: the learner recodes so the set
// points the pilot's pulses step, DEZ + (PDE - 2)·DDE) has the training flight's
// extreme set points as its outer limits, so a pilot who pulses only a little harder
// than in training would put every pulse into a saturation level, an input state
// training never saw, and every forecast would fail. Its outer limits are read
// kSetPointReach times as far from their middle: pulses up to 1.6 times the training's
// are the same low and high levels, while a set point far outside (B747's elevator
// reference, 64 pulses below B4's) still saturates.
//
// Thread safety: pure functions.
#pragma once

#include "augur/idl/library.pb.h"
#include "augur/reasoning/recoding.h"
#include "augur/status.h"

namespace augur::library {

inline constexpr double kSetPointReach = 1.6;

// The recoding the monitor reads `variable` with; `recoding` is its stored one (the
// generative model's).
Result<reasoning::Recoding> ReadingRecoding(const v1::Variable& variable, const reasoning::Recoding& recoding);

}  // namespace augur::library
