// Drawing the images: gnuplot runs each image's script (<png stem>.gp, written beside it by plot.hpp,
// in the run's staging folder when an OutputDir run covers it: atomic_output.hpp) with `outfile`
// set to a hidden temporary name (pid and counter), and each finished image, checked complete (PNG
// signature and IEND chunk) after gnuplot's exit status, is renamed to its name, so a failed run
// leaves no partial PNG and no temporary. gnuplot is started with posix_spawn (child_process.hpp):
// a signal to propopt kills it and throws Interrupted. An image that fails is an OutputError
// (submit() without a batch, Batch::finish() with one); without gnuplot, a warning.
//
// One gnuplot process draws many images: its scripts are fed one after another with `reset session`
// between them, which gives every script the state of a fresh gnuplot (the PNGs are byte-identical
// to one process per image, and cheaper: docs/performance.md). While a Batch is open, render()
// only writes the data and script and queues the image; Batch::finish() draws the queue with a
// small fixed pool of gnuplot processes.
//
//   plot::Batch batch(2);                 // queue the images of this run, draw with 2 processes
//   plot::render(line_plot, dir / "a.png");
//   plot::render(map_plot, dir / "b.png");
//   for (const auto& f : batch.finish()) ...;  // without gnuplot: the images skipped, with their warnings
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "propopt/plot/plot.hpp"

namespace propopt::plot {

// One image to draw: its script is <png stem>.gp in png's folder, run in that folder.
struct Job {
  std::filesystem::path png;
  std::vector<std::string> remove_after;  // intermediate files of the script (names in png's folder)
};

// Draws `jobs` with at most `processes` gnuplot processes in parallel; one Result per job, in order.
// A script that fails stops its process: the images before it are kept, it gets its error (naming
// the script, gnuplot's error and the image), and a new process draws the ones after it.
std::vector<Result> draw(const std::vector<Job>& jobs, int processes);

// Queues the job in the open Batch (Result::queued) or, with none open, draws it now. Thread-safe.
Result submit(Job job);

// The images of one run drawn together. A Batch made while another is open joins it: its images
// go to the open one, which draws and reports them (its own finish() draws nothing, returns none).
class Batch {
 public:
  explicit Batch(int processes);
  ~Batch();  // an unfinished batch (an exception unwound it) closes without drawing
  Batch(const Batch&) = delete;
  Batch& operator=(const Batch&) = delete;

  struct Failure {
    std::filesystem::path png;
    std::string message;  // the warning, also printed on stderr
  };
  // Closes the batch and draws the queued images. Throws OutputError for the first image gnuplot
  // failed to make (all are drawn first); returns the skipped ones (no gnuplot), sorted by image
  // path. Further render() calls draw at once.
  std::vector<Failure> finish();

  std::size_t images() const { return images_; }        // drawn by finish()
  int processes_used() const { return processes_used_; }  // gnuplot processes finish() ran in parallel

 private:
  int processes_;
  bool open_ = true;
  bool joined_ = false;  // another Batch was open: that one owns the queue
  std::size_t images_ = 0;
  int processes_used_ = 0;
};

}  // namespace propopt::plot
