// The strict file and JSON readers of propopt's input (input_file.hpp).
#include "propopt/formats/input_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <sstream>
#include <vector>

#include "propopt/base/errors.hpp"

namespace propopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What the parser is inside of, for the key path of a message and the duplicate-key check.
struct Frame {
  bool array = false;
  std::string key;              // object: the current key
  std::size_t index = 0;        // array: the item being parsed
  std::set<std::string> keys;   // object: the keys seen
};

// Follows the parse through nlohmann's callback (which sees every key, value and bracket in
// document order) and throws InputError at the first breach of a limit.
class StrictWatch {
 public:
  explicit StrictWatch(const std::string& origin) : origin_(origin) {}

  // "propeller.stations[3].r": where the parser is now.
  std::string path() const {
    std::string p;
    constexpr std::size_t kShown = 8;  // a path 64 levels deep is shortened: "a[0][0]... (64 levels)"
    for (const auto& f : frames_) {
      if (&f - frames_.data() == kShown) return p + "... (" + std::to_string(frames_.size()) + " levels)";
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }

  [[noreturn]] void fail(const std::string& what) const {
    const std::string where = path();
    throw InputError(origin_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (frames_.size() >= limits::kMaxJsonDepth)
          fail("nested deeper than " + std::to_string(limits::kMaxJsonDepth) + " levels (the limit)");
        frames_.push_back({event == json::parse_event_t::array_start, {}, 0, {}});
        break;
      case json::parse_event_t::key: {
        const auto& key = parsed.get_ref<const std::string&>();
        check_string(key, "a key");
        Frame& f = frames_.back();
        f.key = key;
        if (!f.keys.insert(key).second) fail("the key appears twice in one object (each key once)");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        item_done();
        break;
      case json::parse_event_t::value:
        if (parsed.is_string()) check_string(parsed.get_ref<const std::string&>(), "a string");
        item_done();
        break;
    }
    return true;
  }

 private:
  void check_string(const std::string& s, const char* what) const {
    if (s.size() > limits::kMaxJsonStringBytes)
      fail(std::string(what) + " of " + std::to_string(s.size()) + " bytes is longer than the limit of " +
           std::to_string(limits::kMaxJsonStringBytes) + " bytes");
    if (s.find('\0') != std::string::npos) fail(std::string(what) + " must not contain a NUL character (\\u0000)");
  }

  // One item of the enclosing array is complete.
  void item_done() {
    if (frames_.empty() || !frames_.back().array) return;
    if (++frames_.back().index > limits::kMaxJsonArrayItems)
      fail("a list of more than " + std::to_string(limits::kMaxJsonArrayItems) + " items (the limit)");
  }

  const std::string& origin_;
  std::vector<Frame> frames_;
};

}  // namespace

std::string read_input_file(const fs::path& path, const std::string& what, std::uintmax_t max_bytes) {
  const std::string name = what + " '" + path.string() + "'";
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(name + " cannot be read: it does not exist");
  if (fs::is_directory(status)) throw InputError(name + " is a folder, not a file");
  if (!fs::is_regular_file(status)) throw InputError(name + " is not a regular file (a device, pipe or socket)");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(name + " cannot be read: " + ec.message());
  if (size > max_bytes) {
    const auto [has, limit] = limits::bytes_texts(static_cast<double>(size), static_cast<double>(max_bytes));
    throw InputError(name + " has " + has + ", more than the limit of " + limit);
  }
  // POSIX reads, not a stream: a read error (EIO from /proc/self/mem, a failing disk) is the
  // input's fault and its reason is errno's, where a filebuf would throw an internal error.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(name + " cannot be opened: " + std::strerror(errno));
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  // At most max_bytes + 1 even if the file grew since it was measured.
  char buffer[1 << 16];
  while (text.size() <= max_bytes) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(name + " cannot be read: " + std::strerror(error));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (text.size() > max_bytes) throw InputError(name + " grew beyond the limit while being read");
  return text;
}

json parse_strict_json(const std::string& text, const std::string& origin) {
  StrictWatch watch(origin);
  try {
    // strict: content after the document is an error; comments are skipped (allowed everywhere).
    return json::parse(text, std::ref(watch), /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::out_of_range&) {
    watch.fail("the number is beyond the range of a double (about 1.8e308)");
  } catch (const json::exception& e) {
    const std::string where = watch.path();
    throw InputError(origin + ": not valid JSON" + (where.empty() ? "" : " (in " + where + ")") + ": " + e.what());
  }
}

json read_strict_json_file(const fs::path& path, const std::string& what) {
  return parse_strict_json(read_input_file(path, what), path.string());
}

}  // namespace propopt
