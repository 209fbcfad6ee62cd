// Which lines of a printout CONMIN writes: every FORMAT of the legacy report (conmin/src/*.cpp
// prints them; the numbers here only stand for the printed fields), the rows of numbers and the
// banner. Any other line is the driver's (a title, a WRITE in the analysis routine).
#include <algorithm>
#include <array>
#include <set>
#include <string>

#include "printout_blocks.hpp"

namespace conmin_diff::detail {

namespace {

/// One sample of each line layout CONMIN prints besides rows of numbers and the banner.
constexpr std::array kConminLines = {
    "CONSTRAINED FUNCTION MINIMIZATION", "UNCONSTRAINED FUNCTION MINIMIZATION",
    "CONTROL PARAMETERS", "IPRINT  NDV    ITMAX    NCON    NSIDE  ICNDIR   NSCAL   NFDG",
    "LINOBJ  ITRM     N1      N2      N3      N4      N5",
    "CT              CTMIN           CTL             CTLMIN",
    "THETA           PHI             DELFUN          DABFUN",
    "FDCH            FDCHM           ALPHAX          ABOBJ1",
    "LOWER BOUNDS ON DECISION VARIABLES (VLB)", "UPPER BOUNDS ON DECISION VARIABLES (VUB)",
    "SCALING VECTOR (SCAL)", "NEW SCALING VECTOR (SCAL)", "LINEAR CONSTRAINT IDENTIFIERS (ISC)",
    "NON-ZERO INDICATES LINEAR CONSTRAINT", "ALL CONSTRAINTS ARE LINEAR",
    "ALL CONSTRAINTS ARE NON-LINEAR", "INITIAL FUNCTION INFORMATION", "OBJ = 0.1E+01",
    "DECISION VARIABLES (X-VECTOR)", "CONSTRAINT VALUES (G-VECTOR)", "THERE ARE 1 ACTIVE CONSTRAINTS",
    "CONSTRAINT NUMBERS ARE", "THERE ARE 1 VIOLATED CONSTRAINTS", "THERE ARE 1 ACTIVE SIDE CONSTRAINTS",
    "DECISION VARIABLES AT LOWER OR UPPER BOUNDS (MINUS INDICATES LOWER BOUND)", "GRADIENT OF OBJ",
    "GRADIENTS OF ACTIVE AND VIOLATED CONSTRAINTS", "CONSTRAINT NUMBER 1",
    "SIDE CONSTRAINT ON VARIABLE 1", "CALCULATED ALPHA = 0.1E+01",
    "ITER = 1 OBJ = 0.1E+01 NO CHANGE IN OBJ", "OBJ = 0.1E+01 NO CHANGE ON OBJ",
    "ITER = 1 OBJ = 0.1E+01", "FINAL OPTIMIZATION INFORMATION", "TERMINATION CRITERION",
    "ITER EQUALS ITMAX", "NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A FEASIBLE DESIGN",
    "ABS(1-OBJ(I-1)/OBJ(I)) LESS THAN DELFUN FOR 3 ITERATIONS",
    "ABS(OBJ(I)-OBJ(I-1)) LESS THAN DABFUN FOR 3 ITERATIONS", "NUMBER OF ITERATIONS = 1",
    "OBJECTIVE FUNCTION WAS EVALUATED 1 TIMES", "CONSTRAINT FUNCTIONS WERE EVALUATED 1 TIMES",
    "GRADIENT OF OBJECTIVE WAS CALCULATED 1 TIMES", "GRADIENTS OF CONSTRAINTS WERE CALCULATED 1 TIMES",
    "A COMPLETELY UNCONSTRAINED FUNCTION WITH A LINEAR OBJECTIVE IS SPECIFIED", "LINOBJ = 1",
    "NCON = 1", "NSIDE = 1", "CONTROL RETURNED TO CALLING PROGRAM", "BEGIN ITERATION NUMBER 1",
    "CT = 0.1E+01 CTL = 0.1E+01 PHI = 0.1E+01", "PUSH-OFF FACTORS, (THETA(I), I=1,NAC)",
    "CONSTRAINT PARAMETER, BETA = 0.1E+01", "SEARCH DIRECTION (S-VECTOR)", "ONE-DIMENSIONAL SEARCH",
    "INITIAL SLOPE = 0.1E+01 PROPOSED ALPHA = 0.1E+01", "** CONSTRAINT 1 HAS ZERO GRADIENT",
    "DELETED FROM ACTIVE SET", "* * DIRECTION FINDING PROCESS DID NOT CONVERGE",
    "* * S-VECTOR MAY NOT BE VALID", "** CALCULATED S-VECTOR IS NOT FEASIBLE", "BETA IS SET TO ZERO",
    "THE NUMBER OF ACTIVE AND VIOLATED CONSTRAINTS EXCEEDS N3-1.",
    "DIMENSIONED SIZE OF MATRICES A AND B AND VECTOR IC IS INSUFFICIENT",
    "OPTIMIZATION TERMINATED AND CONTROL RETURNED TO MAIN PROGRAM.", "PROPOSED DESIGN",
    "ALPHA = 0.1E+01", "X-VECTOR", "CONSTRAINT VALUES",
    "* * * CONSTRAINED ONE-DIMENSIONAL SEARCH INFORMATION * * *", "TWO-POINT INTERPOLATION",
    "THREE-POINT INTERPOLATION", "* * * END OF ONE-DIMENSIONAL SEARCH",
    "* * * UNCONSTRAINED ONE-DIMENSIONAL SEARCH INFORMATION * * *",
    "* * CONMIN DETECTS VLB(I).GT.VUB(I)",
    "FIX IS SET X(I)=VLB(I)=VUB(I) = .5*(VLB(I)+VUB(I) FOR I = 1",
    "* * CONMIN DETECTS INITIAL X(I).LT.VLB(I)", "X(I) = 0.1E+01 VLB(I) = 0.1E+01",
    "X(I) IS SET EQUAL TO VLB(I) FOR I = 1", "* * CONMIN DETECTS INITIAL X(I).GT.VUB(I)",
    "X(I) = 0.1E+01 VUB(I) = 0.1E+01", "X(I) IS SET EQUAL TO VUB(I) FOR I = 1",
    "CONMIN HAS ACHIEVED A SOLUTION OF OBJ LESS THAN -1.0E+40", "SOLUTION APPEARS TOABE UNBOUNDED",
    "OPTIMIZATION IS TERMINATED"};

/// The lines of the banner box (conmin/src/driver.cpp, print_banner).
constexpr std::array kBannerLines = {
    "* * * * * * * * * * * * * * * * * * * * * * * * * * *", "*                 *",
    "*  C O N M I N  *", "*  FORTRAN PROGRAM FOR  *", "*  CONSTRAINED FUNCTION MINIMIZATION  *",
    "C O N M I N"};

template <std::size_t N>
std::set<std::string> skeletons(const std::array<const char*, N>& samples) {
  std::set<std::string> out;
  for (const char* s : samples) out.insert(split_line(s).skeleton);
  return out;
}

}  // namespace

bool numeric_row(const SplitLine& s) {
  if (s.numbers.empty()) return false;
  return std::all_of(s.skeleton.begin(), s.skeleton.end(), [](char ch) { return ch == '#' || ch == ')'; });
}

bool banner_line(const SplitLine& line, std::string_view text) {
  static const std::set<std::string> banner = skeletons(kBannerLines);
  return banner.count(line.skeleton) > 0 || text.find("C O N M I N") != std::string_view::npos;
}

bool written_by_conmin(const SplitLine& line, std::string_view text) {
  static const std::set<std::string> formats = skeletons(kConminLines);
  return numeric_row(line) || formats.count(line.skeleton) > 0 || banner_line(line, text);
}

bool verdict_heading(std::string_view trimmed) { return trimmed.rfind("VERDICT (propopt:", 0) == 0; }

}  // namespace conmin_diff::detail
