// The one table of size limits of propopt's input (beside the value ranges of input_ranges.hpp):
// how large a file, a JSON document, a name or a problem may be before anything is read or
// allocated. A size is checked against the bytes it would need, computed before any conversion,
// and refused as an InputError naming the field, the bytes needed and the limit; `--allow-large`
// lifts the memory budgets (kMaxWorkBytes), never the parser limits (depth, strings, files).
// reference/ASSUMPTIONS.md ("Input limits") says why each value is what it is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace propopt::limits {

// Files: a case, plate case, problem file or CSV table is a few kB (the largest in reference/ is
// 50 kB); a conmin-diff printout of a long IPRINT=5 run is a few MB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
inline constexpr std::uintmax_t kMaxPrintoutBytes = std::uintmax_t{256} << 20;  // 256 MiB

// JSON documents: nesting (reference/ files nest 4 deep), one string value or key (an expression
// is at most a few hundred characters), the items of one array (a station list has ~20).
inline constexpr std::size_t kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxJsonStringBytes = 64 * 1024;
inline constexpr std::size_t kMaxJsonArrayItems = 100000;

// A design-variable name of a problem file (muparser aborts beyond 100 characters).
inline constexpr std::size_t kMaxVariableNameBytes = 64;

// Memory budget of one array a run allocates from the input (CONMIN's work arrays from NDV, NCON
// and N1..N5; the plate's band stiffness matrix from its mesh): beyond it, only with --allow-large.
inline constexpr std::uint64_t kMaxWorkBytes = std::uint64_t{1} << 30;  // 1 GiB

// Values of one `--theta` / `--J` / `--beta75` list or range, and points of one sweep (their product).
inline constexpr double kMaxListValues = 100000;
inline constexpr double kMaxSweepPoints = 1000000;

// The bytes of CONMIN's work arrays (conmin/src/setup.cpp sizes them) for NDV variables, NCON
// constraints and the array dimensions N1..N5 (0: CONMIN's default, as in setup.cpp): A is
// (NDV+2) x (N3+1), B at most (active+1)^2 with at most NCON+NDV active constraints, the rest
// vectors of N2..N5 doubles and ints. In double: no overflow for any input.
struct ConminDimensions {
  double n1 = 0, n2 = 0, n3 = 0, n4 = 0, n5 = 0;
};
double conmin_work_bytes(double ndv, double ncon, const ConminDimensions& given);

// The banded stiffness matrix of a structured mesh of span x chord 9-node elements (the plate of
// `propopt plate`, the blade of the coupled analysis): n_eq = 5 (2 span + 1)(2 chord + 1)
// equations (before the boundary removes any) and half-bandwidth b = 5 (2 (2 chord + 1) + 3) - 1
// (fem numbers the grid chordwise first, so an element spans two grid lines and three nodes); its
// storage is 8 n_eq (b + 1) bytes, the largest allocation of a solve, and its Cholesky
// factorization n_eq b^2 operations.
double band_matrix_bytes(double span_elements, double chord_elements);
double band_factor_flops(double span_elements, double chord_elements);

// The Lanczos iteration of `propopt plate --modes N` on that mesh (fem/src/modal.cpp, Spectra): a
// basis of ncv = min(n_eq, max(2N + 1, N + 20)) vectors of n_eq doubles, and the ncv x ncv
// projected matrix with its eigenvectors (two more). --modes 10000 of a 200 x 40 mesh: 32.4 GB.
double plate_modes_bytes(double span_elements, double chord_elements, double modes);

// The whole coupled analysis of a blade mesh of span x chord elements: two factored plate models
// alive at once (every coupled run factors the metal reference blade first, then a laminate),
// each its band matrix, plus the mesh's Gauss-point data and load basis, kBladeBytesPerElement an
// element. Measured peaks of `propopt analyze` at 250, 500 and 1000 x 4 elements: 54, 99 and
// 187 MB (estimate 43, 86 and 177 MB; the rest is the program itself); 10000 x 4 took 1.78 GB
// (estimate 1.77 GB).
double blade_analysis_bytes(double span_elements, double chord_elements);
inline constexpr double kBladeBytesPerElement = 6400;

// The records a `propopt conmin` run keeps of every iteration until it writes them (the call trace
// of trace.csv, the iteration history and snapshots of history.json, the legacy report), for up
// to ITMAX iterations of NDV variables and NCON constraints: kRecordBytesPerIteration +
// kRecordBytesPerValue (NDV + NCON) an iteration, about half of what was measured (tp37, NDV 3,
// 20000 iterations: 277 MB peak, 13.8 kB an iteration; NDV 200, 3000 iterations: 406 MB, 135 kB),
// so that a run is refused only when its records alone could pass the budget.
double conmin_record_bytes(double ndv, double ncon, double itmax);
inline constexpr double kRecordBytesPerIteration = 6000;
inline constexpr double kRecordBytesPerValue = 300;

// "1.07 GB" (decimal units, 3 significant digits) for the messages.
std::string bytes_text(double bytes);
// bytes_text of a size and of the limit it passes, as exact byte counts when the two would read
// the same ("16777217 bytes" beside "16777216 bytes", never "16.8 MB" beside "16.8 MB").
std::pair<std::string, std::string> bytes_texts(double bytes, double limit);

// InputError "<what> would need <bytes> (limit <limit>; --allow-large to run anyway)" when
// bytes > kMaxWorkBytes and !allow_large; with allow_large, prints the estimate to stderr (and,
// given the floating-point operations, a rough time at kRoughFlopsPerSecond).
// `remedy` ends the message (a subcommand without --allow-large says what to change instead).
void check_work_bytes(double bytes, const std::string& what, bool allow_large, double flops = 0,
                      const std::string& remedy = "--allow-large runs it anyway");
// What one core of the development machine sustains in the banded factorization (a 1000 x 40
// plate mesh, 5.4e11 operations, took 89 s): only for the rough time of --allow-large.
inline constexpr double kRoughFlopsPerSecond = 6e9;

}  // namespace propopt::limits
