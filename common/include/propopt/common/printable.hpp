// User text made safe for a terminal: every string from the user's data (a problem's name, a
// laminate, a path, an expression, an error message quoting them) passes here before it reaches
// stdout or stderr, so that no byte of it is taken as a terminal control (ESC starts an escape
// sequence that can retitle the window, move the cursor or rewrite what was printed; CR and BS
// overwrite the line). C0 controls (0x00-0x1f) but the tab, DEL (0x7f) and the C1 controls
// U+0080-U+009F (in UTF-8, 0xc2 0x80-0x9f) are shown as escapes ("\n", "\r", "\x1b", "\u009b"),
// and so is a byte 0x80-0x9f outside a UTF-8 sequence ("\x9b": an 8-bit terminal takes it as a C1
// control, 0x9b as CSI); everything else, tabs and UTF-8 letters (whose continuation bytes lie in
// 0x80-0xbf) included, is kept as it is.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace propopt_common {

// The length of the UTF-8 sequence of a character at text[i] (2 to 4 bytes: the lead byte gives
// it, each following byte is a continuation byte 0x80-0xbf), or 0 when there is none.
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  if (lead >= 0xc2 && lead <= 0xdf) n = 2;
  else if (lead >= 0xe0 && lead <= 0xef) n = 3;
  else if (lead >= 0xf0 && lead <= 0xf4) n = 4;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if (next < 0x80 || next > 0xbf) return 0;
  }
  return n;
}

// `text` with its control characters escaped; with keep_newlines, '\n' stays a line break (a
// multi-line text of propopt's own, whose fields may come from the user).
inline std::string printable(std::string_view text, bool keep_newlines = false) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    char buf[8];
    if ((byte == '\n' && keep_newlines) || byte == '\t') {
      out += static_cast<char>(byte);
    } else if (byte == '\n') {
      out += "\\n";
    } else if (byte == '\r') {
      out += "\\r";
    } else if (byte < 0x20 || byte == 0x7f) {
      std::snprintf(buf, sizeof buf, "\\x%02x", byte);
      out += buf;
    } else if (byte < 0x80) {
      out += static_cast<char>(byte);
    } else if (const std::size_t n = utf8_sequence_length(text, i); n > 0) {
      const auto second = static_cast<unsigned char>(text[i + 1]);
      if (byte == 0xc2 && second <= 0x9f) {  // U+0080-U+009F, the C1 controls
        std::snprintf(buf, sizeof buf, "\\u%04x", second);
        out += buf;
      } else {
        out.append(text.substr(i, n));
      }
      i += n - 1;
    } else if (byte <= 0x9f) {  // a lone C1 byte
      std::snprintf(buf, sizeof buf, "\\x%02x", byte);
      out += buf;
    } else {
      out += static_cast<char>(byte);
    }
  }
  return out;
}

// True if `text` has a control character (a tab included), which no name, laminate or path needs.
inline bool has_control_character(std::string_view text) {
  return text.find('\t') != std::string_view::npos || printable(text) != text;
}

}  // namespace propopt_common
