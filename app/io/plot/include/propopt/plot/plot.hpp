// A small gnuplot helper: writes the data and the script beside the image, runs gnuplot and makes a
// PNG (pngcairo terminal, or png where cairo is missing); every file through the one writer
// (atomic_output.hpp), an image that gnuplot fails to make is an OutputError. Without gnuplot it prints one warning and
// makes no image; the data and script stay so the plot can be made later.
// Plots: line plots with several curves (on a left and an optional right axis) and horizontal
// reference lines, alone or as panels of one image; 2-D maps of a function of two variables with a
// path drawn on top.
// Legibility rules every plot follows: colours from palette() (no yellow: unreadable on white), a
// reference line dashed in its curve's colour, the key outside below the plot (or in a named inside
// corner) so that it never takes the plot's width, axes ending at the data.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace propopt::plot {

// The line colours in order ("#rrggbb"): Okabe-Ito's colour-blind safe set without its yellow.
const std::vector<std::string>& palette();

// Where the key (legend) goes: outside below the plot, in rows (the default), in an inside corner
// the caller knows to be empty, or nowhere.
enum class KeyPlace { below, top_left, top_right, bottom_left, bottom_right, none };

struct Curve {
  std::string label;
  std::vector<double> x, y;
  std::string style = "linespoints";  // gnuplot "with" style: lines, points, linespoints
  bool right_axis = false;            // plot against y2
  std::string colour;                 // "#rrggbb"; empty: palette()[index of the curve]
};

struct ReferenceLine {
  std::string label;  // empty: no key entry (see LinePlot::reference_key)
  double y = 0.0;
  bool right_axis = false;
  int curve = -1;  // index of the curve whose colour the line takes; -1: dark grey
};

struct LinePlot {
  std::string title, x_label, y_label, y2_label;  // y2_label used if any curve is on the right axis
  std::vector<Curve> curves;
  std::vector<ReferenceLine> reference_lines;  // horizontal, dashed
  // When set, one black dashed key sample with this text stands for all the reference lines (which
  // then have no entries of their own), e.g. "metal blade (dashed, colour of its curve)".
  std::string reference_key;
  KeyPlace key = KeyPlace::below;
  double x_padding = 0.0;  // fraction of the x range left empty at each end (0: the axis ends at the data)
  double x_tic_step = 0.0;  // 0: gnuplot's choice
  double y_min = NAN, y_max = NAN;  // a fixed y range when both are finite (else the data's, 4 % wider)
  bool x_zero_line = false;         // a thin vertical line at x = 0 (e.g. a tornado's baseline)
  std::vector<std::pair<double, std::string>> y_tic_labels;  // named y tics (e.g. a tornado's settings)
  int width = 900, height = 600;  // pixels
};

// Several line plots in one image, each with its own title, axes and key (e.g. one panel per blade
// angle, so that curves of different operating states are never mixed in one frame).
struct PanelPlot {
  std::string title;
  std::vector<LinePlot> panels;  // their width and height are ignored
  int columns = 1;
  int width = 900, height = 600;
};

// A labelled point drawn on top of a map (e.g. a published optimum, the best grid point).
struct Marker {
  std::string label;
  double x = 0.0, y = 0.0;
  std::string style = "points pt 7 ps 2";  // gnuplot "with" style
};

// z(x_i, y_j) on a rectangular grid: z[j * x.size() + i]. NaN cells are left blank.
struct MapPlot {
  std::string title, x_label, y_label, z_label;
  std::vector<double> x, y, z;
  bool contours = true;           // contour lines over the colour map
  int contour_levels = 12;
  std::vector<double> path_x, path_y;  // drawn as a line with points on top (e.g. an optimizer's path)
  std::string path_label;
  std::vector<Marker> markers;
  int width = 900, height = 760;
};

struct Result {
  bool image_written = false;
  bool queued = false;  // in the open plot::Batch (plot_batch.hpp), which reports a failure itself
  std::string message;  // the warning (gnuplot missing) or the error when no image was made
  bool error = false;   // gnuplot ran and failed: plot_batch.hpp throws it as an OutputError
  bool failed() const { return !image_written && !queued; }
};

// The one way a string enters a gnuplot script: a gnuplot string expression whose value is exactly
// `s` (text in single-quoted runs, in which gnuplot substitutes nothing: no backquoted command, no
// macro, no escape; quotes and control characters in double-quoted runs of their own, a control
// character as an octal escape; the runs joined with "."), so that a title, label, key,
// file or folder name from a problem file, a case or --out is shown or used as written and never
// runs as code. The result is always one line.
std::string quoted(const std::string& s);

// True when a gnuplot executable can be run (checked once).
bool gnuplot_available();

// The gnuplot script of a plot (after the PNG preamble) reading `dat`: what render() writes as
// <png stem>.gp, exposed so that tests can check the legibility rules above.
std::string script(const LinePlot& plot, const std::string& dat);
std::string script(const PanelPlot& plot, const std::string& dat);
std::string script(const MapPlot& plot, const std::string& dat);

// Writes <png without extension>.dat and .gp, runs gnuplot and renames the image into place, so a
// failed run leaves no partial PNG (plot_batch.hpp; with a Batch open the image is queued). Throws
// OutputError if a file cannot be written or gnuplot fails, std::runtime_error if the input is
// inconsistent (curve x/y sizes differ, map sizes wrong).
Result render(const LinePlot& plot, const std::filesystem::path& png);
Result render(const PanelPlot& plot, const std::filesystem::path& png);
Result render(const MapPlot& plot, const std::filesystem::path& png);

// A data file written beside the image (name relative to the image's folder).
struct DataFile {
  std::string name, contents;
};
// A hand-written gnuplot script for plots the two kinds above cannot express: `body` follows the
// same PNG preamble (terminal, size, output); the data files are written first, the script as
// <png stem>.gp, and gnuplot is run as for render(). `remove_after`: files the script makes on its
// way (names in the image's folder), removed once it has run.
Result render_script(const std::string& body, const std::vector<DataFile>& data, const std::filesystem::path& png,
                     int width, int height, const std::vector<std::string>& remove_after = {});

}  // namespace propopt::plot
