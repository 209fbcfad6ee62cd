// API-STATUS: stable
// bem: blade element analysis of a propeller (kinematic inflow of the paper's Eqs. (2)-(3), and
// blade element momentum theory with Prandtl's tip loss). One include for the whole module.
#pragma once

#include "bem/analysis.hpp"
#include "bem/propeller.hpp"
#include "bem/section.hpp"
