// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/core/BigBuffers.h>

#include <algorithm>
#include <cstdint>

using marco::core::resizeBig;

TEST(ResizeBig, HoldsTheValuesAskedForWhetherItGrowsShrinksOrReuses)
{
    std::vector<std::int32_t> v;
    resizeBig(v, 3u << 20, std::int32_t{-1});  // 12 MB: new memory, advised
    ASSERT_EQ(v.size(), 3u << 20);
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](std::int32_t x) { return x == -1; }));
    v[17] = 5;
    const auto* memory = v.data();
    resizeBig(v, 1000, std::int32_t{7});  // fits: the memory is kept, every value rewritten
    EXPECT_EQ(v.data(), memory);
    EXPECT_EQ(v, std::vector<std::int32_t>(1000, 7));
    resizeBig(v, 4u << 20);  // grows: zeros
    EXPECT_EQ(v.size(), 4u << 20);
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](std::int32_t x) { return x == 0; }));
    resizeBig(v, 0);
    EXPECT_TRUE(v.empty());
    marco::core::adviseHugePages(nullptr, 0);  // (advice on nothing is harmless)
}
