#pragma once

// Feasibility of wrenches, in one include: the required wrench, margins
// against an H-rep, the lifted LP and the limits that bind.

#include "actpoly/wrench/binding_limits.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/required_wrench.h"
