// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/robot/Pioneer2DX.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace marco::robot::pioneer2dx;
using mrpt::math::TPoint2D;

TEST(Pioneer2DX, TheBodyOutlineRunsRoundTheRectangleAtMostTheSpacingApart)
{
    for (const double spacing : {0.02, 0.05, 1.0})
    {
        const auto outline = bodyOutline(spacing);
        ASSERT_GE(outline.size(), 4u);
        const double hw = kWidth / 2;
        for (std::size_t k = 0; k < outline.size(); ++k)
        {
            const TPoint2D& p = outline[k];
            const bool onSide = std::abs(std::abs(p.y) - hw) < 1e-12 && p.x >= kBodyRear - 1e-12 &&
                                p.x <= kBodyFront + 1e-12;
            const bool onEnd =
                (std::abs(p.x - kBodyFront) < 1e-12 || std::abs(p.x - kBodyRear) < 1e-12) &&
                std::abs(p.y) <= hw + 1e-12;
            EXPECT_TRUE(onSide || onEnd) << "point " << k << " (" << p.x << ", " << p.y << ")";
            const TPoint2D& next = outline[(k + 1) % outline.size()];
            EXPECT_LE((next - p).norm(), spacing + 1e-12) << "point " << k;
        }
        for (const TPoint2D corner : {TPoint2D(kBodyFront, hw), TPoint2D(kBodyRear, hw),
                                      TPoint2D(kBodyRear, -hw), TPoint2D(kBodyFront, -hw)})
        {
            EXPECT_TRUE(std::any_of(outline.begin(), outline.end(),
                                    [&](const TPoint2D& p) { return (p - corner).norm() < 1e-12; }))
                << "corner (" << corner.x << ", " << corner.y << ") at spacing " << spacing;
        }
        EXPECT_EQ(outline.front(), TPoint2D(kBodyFront, hw)) << "from the front left corner";
    }
    EXPECT_EQ(bodyOutline(0.02).size(), 82u) << "44 cm and 38 cm sides, 2 cm apart";
    EXPECT_THROW(bodyOutline(0), std::invalid_argument);
    EXPECT_THROW(bodyOutline(std::nan("")), std::invalid_argument);
}
