// Text built in memory for an output file (a CSV, a report, a gnuplot script): a string stream
// whose failure is an error at once. std::ostringstream swallows the std::bad_alloc of a string
// that cannot grow (it sets badbit and drops the rest), so a file would be committed cut short
// with exit 0; this one rethrows it (propopt: exit 5, nothing committed).
//
//   propopt_common::OutputText csv;   // instead of std::ostringstream
//   csv << header << rows;            // std::bad_alloc here, never a silently shorter text
#pragma once

#include <ios>
#include <sstream>

namespace propopt_common {

class OutputText : public std::ostringstream {
 public:
  OutputText() { exceptions(std::ios::badbit); }
};

}  // namespace propopt_common
