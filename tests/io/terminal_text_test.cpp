// The text propopt shows on a terminal. printable() escapes every control character of
// the user's data (the C0 set but the tab, DEL, the UTF-8 C1 set) and keeps the rest byte for
// byte; the size messages never show a size and its limit as the same number.
#include <gtest/gtest.h>

#include <string>

#include "propopt/base/input_limits.hpp"
#include "propopt/common/printable.hpp"

using propopt_common::has_control_character;
using propopt_common::printable;

TEST(Printable, EscapeSequencesAreShownNotSent) {
  EXPECT_EQ(printable("tp\x1b]0;pwned\x07\x1b[2J37"), "tp\\x1b]0;pwned\\x07\\x1b[2J37");
  EXPECT_EQ(printable("a\rb\bc\x7f"), "a\\rb\\x08c\\x7f");
  EXPECT_EQ(printable("csi \xc2\x9b" "31m"), "csi \\u009b31m");  // U+009B, the 8-bit CSI
  // The same CSI as one raw byte (Latin-1 text, or a byte cut from its sequence): an 8-bit
  // terminal takes it as CSI too.
  EXPECT_EQ(printable("csi \x9b" "31m"), "csi \\x9b31m");
  EXPECT_EQ(printable("cut \xe2\x80"), "cut \xe2\\x80");  // 0xe2 0x80 without its third byte
}

TEST(Printable, ContinuationBytesOfALetterAreNotControls) {
  // "e with caron" is 0xc4 0x9b and the euro sign 0xe2 0x82 0xac: their 0x80-0x9f bytes stay.
  EXPECT_EQ(printable("\xc4\x9b \xe2\x82\xac \xf0\x9f\x9a\x81"), "\xc4\x9b \xe2\x82\xac \xf0\x9f\x9a\x81");
  EXPECT_EQ(printable("Latin-1 \xe9t\xe9"), "Latin-1 \xe9t\xe9");  // 0xa0-0xff alone: kept as before
}

TEST(Printable, NewlinesAreEscapedInALineAndKeptInAText) {
  EXPECT_EQ(printable("[0/90/\n30]s"), "[0/90/\\n30]s");
  EXPECT_EQ(printable("line 1\nline 2\n", true), "line 1\nline 2\n");
}

TEST(Printable, OrdinaryTextIsUnchanged) {
  for (const std::string text : {"tp37", "Rosen-Suzuki (manual ex. 1)", "Fl\xc3\xbc" "gel \xe2\x80\x93 \xc2\xb0", "a\tb",
                                 "C:\\path with spaces"})
    EXPECT_EQ(printable(text), text);
}

TEST(Printable, ATabIsAControlCharacterOfANameThoughShownAsIs) {
  EXPECT_TRUE(has_control_character("[0/90/\t30]s"));
  EXPECT_TRUE(has_control_character("x\n"));
  EXPECT_FALSE(has_control_character("[0/90/theta]s"));
}

// "16.8 MB, more than the limit of 16.8 MB" (16777217 against 16777216 bytes).
TEST(BytesTexts, ASizeJustOverItsLimitIsShownInBytes) {
  const auto [size, limit] = propopt::limits::bytes_texts(16777217.0, 16777216.0);
  EXPECT_EQ(size, "16777217 bytes");
  EXPECT_EQ(limit, "16777216 bytes");
  const auto [far, limit2] = propopt::limits::bytes_texts(9.11e9, 1073741824.0);
  EXPECT_EQ(far, "9.11 GB");
  EXPECT_EQ(limit2, "1.07 GB");
}
