// User text made safe for a terminal: every string from the user's data (a problem's name, a
// laminate, a path, an expression, an error message quoting them) passes here before it reaches
// stdout or stderr, so that no byte of it is taken as a terminal control (ESC starts an escape
// sequence that can retitle the window, move the cursor or rewrite what was printed; CR and BS
// overwrite the line). C0 controls (0x00-0x1f) but the tab, DEL (0x7f) and the C1 controls
// U+0080-U+009F (in UTF-8, 0xc2 0x80-0x9f) are shown as escapes ("\n", "\r", "\x1b", "\u009b");
// everything else, tabs and UTF-8 letters included, is kept as it is.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace propopt_common {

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
    } else if (byte == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(text[++i]));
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
