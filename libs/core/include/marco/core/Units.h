// SPDX-License-Identifier: BSD-3-Clause
// SI inside (metres, radians); files and the UI speak millimetres and degrees.
#pragma once

#include <mrpt/core/bits_math.h>

namespace marco
{
/** Divides, as the parameter files' loader does: 700 mm is exactly 0.7 m. */
constexpr double mm2m(double mm) noexcept
{
    return mm / 1e3;
}
constexpr double m2mm(double m) noexcept
{
    return m * 1e3;
}
using mrpt::DEG2RAD;
using mrpt::RAD2DEG;

}  // namespace marco
