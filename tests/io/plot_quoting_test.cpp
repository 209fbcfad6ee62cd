// Strings from a problem file, a case or --out enter a gnuplot script only through plot::quoted():
// gnuplot must read back exactly the string and run none of it. The hostile strings are the ones
// an audit used to run commands through the pictures: a backquoted command (substituted inside
// gnuplot's double quotes), a closing quote followed by system(), a newline followed by `!cmd`
// (gnuplot's shell escape at the start of a line), a macro and a lone backslash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_run.hpp"  // legacy::TempDir
#include "propopt/plot/plot.hpp"
#include "propopt/runtime/child_process.hpp"

namespace fs = std::filesystem;
using propopt::plot::quoted;

namespace {

// Each payload creates the file `canary` in the working folder if gnuplot runs it.
std::vector<std::string> hostile_strings() {
  return {"x `touch canary`",
          "x\" . system(\"touch canary\") . \"",
          "x'; system('touch canary'); '",
          "x\n!touch canary\n",
          "x\r\n!touch canary",
          "x\\\" `touch canary` \\",
          "@canary_macro `touch canary`",
          "tab\there, bell\a, escape \x1b[31mred\x1b[0m, delete \x7f",
          "",
          "CONMIN's path: it's \"quoted\" \\n not a newline",
          "UTF-8 \xce\xb8 = 30\xc2\xb0",
          "'leading quote",
          "''two quotes'' and '''three'''",
          "o'\n!touch canary\n'"};
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// Whatever it quotes, the expression is one script line: no control character outside an escape.
TEST(PlotQuoting, TheExpressionIsOneLineOfPrintableText) {
  for (const auto& s : hostile_strings()) {
    const std::string q = quoted(s);
    for (const char c : q) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << q;
    EXPECT_FALSE(q.empty());
  }
  EXPECT_EQ(quoted("plain"), "'plain'");
  EXPECT_EQ(quoted("it's"), "'it'.\"'\".'s'");
  EXPECT_EQ(quoted("''x''"), "\"''\".'x'.\"''\"");
  EXPECT_EQ(quoted(""), "''");
  EXPECT_EQ(quoted("a\nb"), "'a'.\"\\012\".'b'");
  EXPECT_EQ(quoted("\tb"), "\"\\011\".'b'");
}

// gnuplot itself prints each quoted string back unchanged, and no payload runs.
TEST(PlotQuoting, GnuplotReadsTheStringBackAndRunsNothing) {
  if (!propopt::plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir dir("propopt_plot_quoting");
  for (const auto& s : hostile_strings()) {
    SCOPED_TRACE(quoted(s));
    fs::remove(dir / "printed.txt");
    {
      std::ofstream gp(dir / "print.gp", std::ios::binary);
      gp << "canary_macro = 'system(\"touch canary\")'\n"
         << "cd " << quoted(dir.path().string()) << "\n"
         << "set print 'printed.txt'\n"
         << "print " << quoted(s) << "\n"
         << "unset print\n";
    }
    const propopt::ChildStatus status = propopt::run_child({"gnuplot", (dir / "print.gp").string()}, dir / "gnuplot.log");
    EXPECT_TRUE(status.ok()) << status.text() << ": " << read_text(dir / "gnuplot.log");
    EXPECT_EQ(read_text(dir / "printed.txt"), s + "\n");
    EXPECT_FALSE(fs::exists(dir / "canary"));
  }
}

// A whole picture with hostile text in its title, labels, key and file folder still draws, and
// nothing runs: the folder name has a newline and `!cmd` in it, as an --out path may.
TEST(PlotQuoting, APictureWithHostileTextDrawsAndRunsNothing) {
  if (!propopt::plot::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const legacy::TempDir dir("propopt_plot_quoting_picture");
  const fs::path folder = dir / "out\n!touch canary\n`touch canary`'";
  fs::create_directories(folder);
  propopt::plot::LinePlot p;
  p.title = hostile_strings()[0];
  p.x_label = hostile_strings()[1];
  p.y_label = hostile_strings()[3];
  p.curves.push_back({hostile_strings()[2], {0, 1, 2}, {0, 1, 4}, "linespoints", false, {}});
  p.reference_lines.push_back({hostile_strings()[6], 2.0});
  const auto r = propopt::plot::render(p, folder / "line.png");
  EXPECT_TRUE(r.image_written) << r.message;
  EXPECT_TRUE(fs::exists(folder / "line.png"));
  for (const auto& d : {dir.path(), folder, fs::current_path()}) EXPECT_FALSE(fs::exists(d / "canary")) << d;
}
