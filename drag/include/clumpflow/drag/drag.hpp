// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Everything of the drag module in one include (see docs/drag_models.md).
#include "clumpflow/drag/argument_checks.hpp"
#include "clumpflow/drag/clump_drag.hpp"
#include "clumpflow/drag/fluid.hpp"
#include "clumpflow/drag/ganser.hpp"
#include "clumpflow/drag/gidaspow.hpp"
#include "clumpflow/drag/haider_levenspiel.hpp"
#include "clumpflow/drag/holzer_sommerfeld.hpp"
#include "clumpflow/drag/registry.hpp"
#include "clumpflow/drag/shape_factors.hpp"
#include "clumpflow/drag/sphere_drag.hpp"
#include "clumpflow/drag/voidage.hpp"
#include "clumpflow/drag/weight_coefficients.hpp"
#include "clumpflow/drag/weighting_factor.hpp"
