// propopt_common::OutputText, the text stream of every output file: a string that cannot grow
// part-way through (the address space limited in a child process) is std::bad_alloc at once,
// where std::ostringstream drops the rest silently and hands back a shorter text.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "cli_run.hpp"  // legacy::built_with_address_sanitizer
#include "propopt/common/output_text.hpp"

namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;
constexpr std::size_t kMeant = 256 * kChunk;  // far more than the child may allocate

// The child's address space now plus `room` becomes its limit (ulimit -v).
void limit_address_space(std::size_t room) {
  std::ifstream status("/proc/self/status");
  std::string key;
  std::size_t kib = 0;
  while (status >> key)
    if (key == "VmSize:" && status >> kib) break;
  const rlim_t limit = kib * 1024 + room;
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_AS, &r);
}

// Writes kMeant bytes into `s`; 1 if the text came out shorter without an exception, 2 if
// std::bad_alloc came out, 0 if it was all written.
template <class Stream>
int fill(Stream& s) {
  const std::string chunk(kChunk, 'x');
  try {
    for (std::size_t i = 0; i < kMeant / kChunk; ++i) s << chunk;
    return s.view().size() < kMeant ? 1 : 0;  // no copy: what the stream holds
  } catch (const std::bad_alloc&) {
    return 2;
  }
}

// Runs fill() on a fresh Stream in a child with 64 MiB of room; its result.
template <class Stream>
int fill_in_a_child() {
  const pid_t child = ::fork();
  if (child == 0) {
    limit_address_space(std::size_t{64} << 20);
    Stream s;
    ::_exit(fill(s));
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

}  // namespace

TEST(OutputText, AStringThatCannotGrowIsBadAllocNotAShorterText) {
  if (legacy::built_with_address_sanitizer()) GTEST_SKIP() << "an address-space limit cannot hold an AddressSanitizer build";
  EXPECT_EQ(fill_in_a_child<std::ostringstream>(), 1);  // std::ostream swallows the failure
  EXPECT_EQ(fill_in_a_child<propopt_common::OutputText>(), 2);
}
