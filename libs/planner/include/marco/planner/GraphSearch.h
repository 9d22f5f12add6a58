// SPDX-License-Identifier: BSD-3-Clause
// Searches over a roadmap [6.2.2]: A* (optimal, the default) and the thesis' backtracking.
#pragma once

#include <marco/planner/PlannerParams.h>
#include <marco/planner/Roadmap.h>

#include <chrono>
#include <functional>
#include <vector>

namespace marco::planner
{
struct SearchResult
{
    std::vector<int> path;  //!< node indices from start to goal; empty when none was found
    double length{0};       //!< m
    std::size_t iterations{0};
    std::size_t paths_found{0};
    bool stopped_by_limit{false};  //!< backtracking: a limit ended the search early
};

/** A* with the straight-line distance as heuristic. usable(u, v), when given, decides
 *  whether a link may be taken (lazy checking asks the map then, once per link). */
SearchResult aStar(const Roadmap& rm, int start, int goal,
                   const std::function<bool(int, int)>& usable = {});

/** The thesis' search: enumerate simple paths depth first from the start (children nearest
 *  the goal first), keep the shortest that reaches the goal, stop after max_paths paths,
 *  max_iterations steps or max_time, returning the best path so far. `elapsed` (s since the
 *  search began) is injected so tests control time. */
SearchResult backtrack(const Roadmap& rm, int start, int goal, const SearchParams& limits,
                       const std::function<double()>& elapsed);

}  // namespace marco::planner
