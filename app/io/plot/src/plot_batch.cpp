// gnuplot processes fed many scripts (plot_batch.hpp): a driver script per process loads each
// image's own script after `reset session`, closes its output and prints a marker, so that the
// images finished before a failing script are known and kept.
#include "propopt/plot/plot_batch.hpp"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "propopt/base/errors.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/runtime/child_process.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt::plot {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDoneMarker = "propopt-plot-done ";

fs::path folder_of(const fs::path& png) { return fs::absolute(png.parent_path().empty() ? fs::path(".") : png.parent_path()); }

fs::path script_of(const fs::path& png) {
  fs::path p = png;
  return p.replace_extension(".gp");
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A complete PNG: the 8-byte signature first, the IEND chunk (length 0, "IEND", its CRC) last
// (PNG specification, 5.2 and 11.2.5). A process stopped while writing leaves neither end right.
bool complete_png(const fs::path& file) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  const std::string bytes = read_text(file);
  return bytes.size() >= signature.size() + iend.size() && bytes.compare(0, signature.size(), signature) == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

// Where one job is drawn: its folder in the run's staging (atomic_output.hpp), and the hidden
// temporary name gnuplot writes the image to there.
struct Place {
  fs::path folder, temporary;
};

// The driver of one process: every job's script loaded in its folder with the temporary output.
std::string driver(const std::vector<const Job*>& jobs, const std::vector<Place>& places) {
  propopt_common::OutputText s;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (i > 0) s << "reset session\n";  // the state of a fresh gnuplot, user variables included
    s << "cd " << quoted(places[i].folder.string()) << "\n"
      << "outfile = " << quoted(places[i].temporary.filename().string()) << "\n"
      << "load " << quoted(script_of(jobs[i]->png).filename().string()) << "\n"
      << "unset output\n"  // closes the image file
      << "print " << quoted(kDoneMarker + std::to_string(i)) << "\n";
  }
  return s.str();
}

// How many jobs printed their marker, and gnuplot's last message after the last marker.
std::size_t finished(const std::string& log, std::string& last_message) {
  std::istringstream in(log);
  std::size_t done = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(kDoneMarker, 0) == 0) {
      done = static_cast<std::size_t>(std::stoul(line.substr(std::string(kDoneMarker).size()))) + 1;
      last_message.clear();
    } else if (line.find_first_not_of(" \t^") != std::string::npos) {
      last_message = line;
    }
  }
  return done;
}

// Moves a finished, complete image to its name (in the staging), or reports it; removes the
// script's intermediate files.
Result settle(const Job& job, const Place& place, bool ran, const std::string& gnuplot_message) {
  std::error_code ec;
  Result r;
  if (ran && complete_png(place.temporary)) {
    OutputDir::settle(place.temporary, place.folder / job.png.filename());
    r.image_written = true;
  } else {
    // gnuplot says nothing when its image cannot be written: the system's reason is asked for (a
    // full disk), before the cut image is removed and frees the room it took.
    const std::string system_reason = ran ? OutputDir::write_failure(place.folder) : std::string();
    fs::remove(place.temporary, ec);
    const std::string why = ran ? "no complete PNG: " + (system_reason.empty() ? std::string("incomplete image") : system_reason)
                                : "gnuplot: " + (gnuplot_message.empty() ? std::string("stopped") : gnuplot_message);
    r.message = "cannot draw " + job.png.string() + ": gnuplot failed on " + script_of(job.png).string() + " (" + why + ")";
    r.error = true;
  }
  for (const auto& f : job.remove_after) fs::remove(place.folder / f, ec);
  return r;
}

// Removes the files of one gnuplot process (also when an interruption unwinds past it).
struct Leftovers {
  std::vector<fs::path> files;
  ~Leftovers() {
    std::error_code ec;
    for (const auto& f : files) fs::remove(f, ec);
  }
};

// One process at a time over `jobs` (restarted after a failing script); results into `out`.
void draw_serially(const std::vector<const Job*>& jobs, std::vector<Result*> out) {
  std::size_t first = 0;
  while (first < jobs.size()) {
    const std::vector<const Job*> rest(jobs.begin() + static_cast<std::ptrdiff_t>(first), jobs.end());
    std::vector<Place> places;
    Leftovers leftovers;
    for (const Job* j : rest) {
      const fs::path folder = OutputDir::staging_folder(folder_of(j->png));
      places.push_back({folder, OutputDir::temporary_path(folder, j->png.filename().string())});
      leftovers.files.push_back(places.back().temporary);
    }
    const fs::path dir = places.front().folder;
    const fs::path script = OutputDir::temporary_path(dir, "plots.gp"), log = OutputDir::temporary_path(dir, "plots.log");
    leftovers.files.push_back(script);
    leftovers.files.push_back(log);
    OutputDir::write_file(script, driver(rest, places));
    const ChildStatus status = run_child({"gnuplot", script.string()}, log);
    std::string message;
    std::size_t done = finished(read_text(log), message);
    if (status.ok()) done = rest.size();  // every script ran (its image is still checked)
    else if (message.empty()) message = status.text();
    for (std::size_t i = 0; i < done; ++i) *out[first + i] = settle(*rest[i], places[i], true, {});
    if (done < rest.size()) *out[first + done] = settle(*rest[done], places[done], false, message);
    first += done + 1;
  }
}

std::mutex queue_mutex;
std::vector<Job>* open_queue = nullptr;  // the open Batch's queue

}  // namespace

std::vector<Result> draw(const std::vector<Job>& jobs, int processes) {
  std::vector<Result> results(jobs.size());
  if (jobs.empty()) return results;
  if (!gnuplot_available()) {
    for (std::size_t i = 0; i < jobs.size(); ++i)
      results[i] = {false, false, "warning: gnuplot not found: no image " + jobs[i].png.string() + " (data and script written beside it)"};
    return results;
  }
  // Round-robin, so that the costly maps (queued together) are spread over the processes.
  const std::size_t pool = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(processes, 1)), 1, jobs.size());
  std::vector<std::vector<const Job*>> share(pool);
  std::vector<std::vector<Result*>> into(pool);
  for (std::size_t i = 0; i < jobs.size(); ++i) share[i % pool].push_back(&jobs[i]), into[i % pool].push_back(&results[i]);
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(pool);
  for (std::size_t p = 0; p < pool; ++p)
    workers.emplace_back([&, p] {
      try {
        draw_serially(share[p], into[p]);
      } catch (...) {
        errors[p] = std::current_exception();
      }
    });
  for (auto& w : workers) w.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  // A Ctrl-C at the terminal reaches gnuplot too: its failed image is the stop, not an output error.
  throw_if_interrupted();
  return results;
}

Result submit(Job job) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (open_queue) {
      open_queue->push_back(std::move(job));
      return {false, true, {}};
    }
  }
  Result r = draw({job}, 1).front();
  if (r.error) throw OutputError(r.message);
  if (!r.image_written) std::cerr << propopt_common::printable(r.message) << '\n';
  return r;
}

namespace {
std::vector<Job> batch_queue;
}

Batch::Batch(int processes) : processes_(processes) {
  std::lock_guard<std::mutex> lock(queue_mutex);
  joined_ = open_queue != nullptr;
  if (joined_) return;
  batch_queue.clear();
  open_queue = &batch_queue;
}

Batch::~Batch() {
  std::lock_guard<std::mutex> lock(queue_mutex);
  if (!open_ || joined_) return;
  open_queue = nullptr;  // the failed run draws nothing more
  batch_queue.clear();
}

std::vector<Batch::Failure> Batch::finish() {
  std::vector<Job> jobs;
  {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (!open_ || joined_) return {};
    open_ = false;
    open_queue = nullptr;
    jobs.swap(batch_queue);
  }
  images_ = jobs.size();
  processes_used_ = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(processes_, 1)), jobs.size()));
  const std::vector<Result> results = draw(jobs, processes_);
  std::vector<Failure> failures;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!results[i].image_written) failures.push_back({jobs[i].png, results[i].message});
  std::sort(failures.begin(), failures.end(), [](const Failure& a, const Failure& b) { return a.png < b.png; });
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (results[i].error) {
      const std::size_t more = failures.size() - 1;
      throw OutputError(results[i].message +
                        (more ? " (and " + std::to_string(more) + " more failed images)" : std::string()));
    }
  for (const auto& f : failures) std::cerr << propopt_common::printable(f.message) << '\n';
  return failures;
}

}  // namespace propopt::plot
