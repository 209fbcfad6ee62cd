// The strict reader behind every JSON input (input_file.hpp): what it refuses, where it says the
// fault is (the key path), and that it accepts every valid document unchanged, comments included.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/formats/input_file.hpp"

namespace propopt {
namespace {

std::string message_of(const std::string& text) {
  try {
    (void)parse_strict_json(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(StrictJson, ValidDocumentWithCommentsIsReadAsIs) {
  const auto j = parse_strict_json("// a comment\n{\"a\": [1, {\"b\": \"x\"}], /* another */ \"c\": 1e308}\n", "f.json");
  EXPECT_EQ(j["a"][1]["b"], "x");
  EXPECT_EQ(j["c"].get<double>(), 1e308);
}

TEST(StrictJson, DuplicateKeyNamesItsPath) {
  EXPECT_EQ(message_of(R"({"a": {"b": 1, "b": 2}})"), "f.json: a.b: the key appears twice in one object (each key once)");
  // The same key in two different objects is fine.
  EXPECT_EQ(message_of(R"({"a": {"b": 1}, "c": {"b": 2}, "d": [{"b": 1}, {"b": 2}]})"), "(accepted)");
}

TEST(StrictJson, ContentAfterTheDocumentIsAnError) {
  EXPECT_NE(message_of("{} {}").find("expected end of input"), std::string::npos);
  EXPECT_NE(message_of("{\"a\": 1} x").find("not valid JSON"), std::string::npos);
}

TEST(StrictJson, NumberBeyondDoubleNamesTheArrayItem) {
  EXPECT_EQ(message_of(R"({"a": [1, 2, -1e999]})"), "f.json: a[2]: the number is beyond the range of a double (about 1.8e308)");
}

TEST(StrictJson, NestingBeyondTheLimitIsRefusedAtTheLimit) {
  const auto depth = limits::kMaxJsonDepth;
  EXPECT_EQ(message_of(std::string(depth, '[') + std::string(depth, ']')), "(accepted)");
  EXPECT_NE(message_of(std::string(depth + 1, '[') + std::string(depth + 1, ']')).find("nested deeper than 64 levels"),
            std::string::npos);
}

TEST(StrictJson, NulAndOverlongStringsAreRefused) {
  EXPECT_EQ(message_of(R"({"e": "x1\u0000+1"})"), "f.json: e: a string must not contain a NUL character (\\u0000)");
  const std::string long_value(limits::kMaxJsonStringBytes + 1, 'x');
  EXPECT_NE(message_of("{\"e\": \"" + long_value + "\"}").find("longer than the limit of 65536 bytes"), std::string::npos);
}

TEST(StrictJson, OverlongListIsRefused) {
  std::string list = "[0";
  for (std::size_t i = 0; i < limits::kMaxJsonArrayItems; ++i) list += ",0";
  EXPECT_NE(message_of(list + "]").find("more than 100000 items"), std::string::npos);
}

TEST(InputFile, FolderAndDeviceAreRefusedBeforeReading) {
  const auto message = [](const std::string& path) {
    try {
      (void)read_input_file(path, "table");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("/"), "table '/' is a folder, not a file");
  EXPECT_EQ(message("/dev/zero"), "table '/dev/zero' is not a regular file (a device, pipe or socket)");
  EXPECT_EQ(message("/no/such/file"), "table '/no/such/file' cannot be read: it does not exist");
}

TEST(InputLimits, BytesAreShownInDecimalUnits) {
  EXPECT_EQ(limits::bytes_text(512), "512 bytes");
  EXPECT_EQ(limits::bytes_text(static_cast<double>(limits::kMaxWorkBytes)), "1.07 GB");
  EXPECT_EQ(limits::bytes_text(5.35e9), "5.35 GB");
}

}  // namespace
}  // namespace propopt
