// Text from outside Augur made safe to print on a terminal. A library's descriptions,
// strategies and variable names, the wire's model names, reasons and errors, the header
// and fields of a file a user gave: any of them may hold what a terminal acts on instead
// of drawing (ESC [2J clears the screen, ESC ]0;title BEL sets the window title, the C1
// CSI U+009B does the same in one code point, a bare CR or a backspace overwrites what
// was printed, U+202E shows the text after it reversed). Printable() gives each such
// character a visible form, so the reader sees what the text holds and nothing in it acts:
//
//   \n \r \t     newline, carriage return, tab (newline and tab are kept as they are
//                in TextShape::kMultiLine text)
//   \xHH         every other C0 control (ESC is \x1b, BEL \x07, backspace \x08), DEL
//                (\x7f), and each byte that is not part of valid UTF-8 (\xff)
//   \uHHHH       a C1 control (U+0080..U+009F: \u009b) and a character that reorders or
//                hides the text around it (NeedsEscape below: U+202E is \u202e)
//   \UHHHHHHHH   the invisible tag characters U+E0000..U+E007F
//
// Everything else, printable ASCII and valid UTF-8 in any script, is kept byte for byte.
// A backslash is not doubled: the result is for reading, not for parsing back. It holds
// only printable characters (and newlines and tabs when kept), so Printable() of it is
// itself. The console's screen (one cell per character) and the JSON writer give the
// same characters forms of their own, with DecodeUtf8 and NeedsEscape.
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace augur {

enum class TextShape {
  kOneLine,    // a field, a name, a log line: a newline or a tab is shown as \n, \t
  kMultiLine,  // a text of several lines: newlines and tabs are kept
};

// `text` with every control, hiding character and invalid byte in its visible form.
std::string Printable(std::string_view text, TextShape shape = TextShape::kOneLine);

// The code point of `text` that starts at `at`, and `at` moved past it; nullopt when
// the byte at `at` does not start valid UTF-8 (overlong, a surrogate, beyond U+10FFFF,
// cut short), and `at` moved past that one byte.
std::optional<char32_t> DecodeUtf8(std::string_view text, std::size_t& at);

// A code point a terminal acts on instead of drawing, or that changes or hides the text
// around it: the C0 and C1 controls and DEL; the bidi controls (U+061C, U+200E, U+200F,
// U+202A..U+202E, U+2066..U+2069); the line and paragraph separators U+2028, U+2029; the
// invisible U+200B, U+2060..U+2064, U+FEFF, U+FFF9..U+FFFB and tags U+E0000..U+E007F.
// The joiners U+200C and U+200D are kept: Persian, the Indic scripts and emoji need them.
bool NeedsEscape(char32_t c);

}  // namespace augur
