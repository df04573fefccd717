// Umbrella header: the whole public C++ API of auvplan.
#pragma once

#include "auvplan/config.hpp"
#include "auvplan/error.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/verdict.hpp"
#include "auvplan/random/random_stream.hpp"
#include "auvplan/version.hpp"
