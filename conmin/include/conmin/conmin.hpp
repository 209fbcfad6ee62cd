// conmin: a faithful C++ port of NASA's CONMIN (Vanderplaats 1973, the 1979 NASA-Ames double
// precision version): the method of feasible directions with reverse communication.
// The umbrella header: every public C++ header of the library (the C interface is conmin_c.h).
// API-STATUS: stable
#pragma once

#include <conmin/minimize.hpp>
#include <conmin/options.hpp>
#include <conmin/solver.hpp>
#include <conmin/verdict.hpp>
