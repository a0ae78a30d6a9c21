// What the tests of every tool check of their output when its input was hostile: that
// nothing a terminal acts on came through. Spelled out here byte by byte, apart from
// augur/printable.h, so the check does not share a mistake with what it checks.
#pragma once

#include <gtest/gtest.h>

#include <string_view>

#include "augur/printable.h"

namespace augur::testing {

// ESC (CSI, OSC, DCS all start with it), BEL (ends an OSC), a bare CR and a backspace
// (overwrite what was printed), the C1 controls U+0080..U+009F in UTF-8 (0xC2 0x9B is a
// CSI of its own) and U+202E (shows the text after it reversed).
inline ::testing::AssertionResult NothingActsOnATerminal(std::string_view output) {
  const auto failure = [&](std::size_t at, const char* what) {
    return ::testing::AssertionFailure() << what << " at byte " << at << ": "
                                         << Printable(output.substr(at > 20 ? at - 20 : 0, 40));
  };
  for (std::size_t at = 0; at < output.size(); ++at) {
    const auto byte = static_cast<unsigned char>(output[at]);
    const auto next = at + 1 < output.size() ? static_cast<unsigned char>(output[at + 1]) : 0;
    if (byte == 0x1b) return failure(at, "ESC");
    if (byte == 0x07) return failure(at, "BEL");
    if (byte == '\r') return failure(at, "CR");
    if (byte == '\b') return failure(at, "backspace");
    if (byte == 0xC2 && next >= 0x80 && next <= 0x9F) return failure(at, "a C1 control");
    if (output.substr(at, 3) == "\xe2\x80\xae") return failure(at, "RIGHT-TO-LEFT OVERRIDE");
  }
  return ::testing::AssertionSuccess();
}

}  // namespace augur::testing
