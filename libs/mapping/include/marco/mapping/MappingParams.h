// SPDX-License-Identifier: BSD-3-Clause
// A map built from the sonars: which poses place the echoes, the grid's cell, how far echoes
// are trusted, and how strongly one echo moves a cell (MRPT's sonar cone insertion,
// COccupancyGridMap2D::insertObservation of a CObservationRange). INI section [mapping]
// (config/mapping.ini).
#pragma once

#include <marco/core/Params.h>
#include <marco/core/Units.h>
#include <marco/mapping/OdometryCalibration.h>
#include <mrpt/typemeta/TEnumType.h>

namespace marco::mapping
{
/** Where the robot was when an echo came back. */
enum class PoseSource
{
    Odometry,     //!< the wheels' dead reckoning (what a real robot has)
    GroundTruth,  //!< a simulator's true pose (the best a map can be)
    Localized,    //!< the sonar localiser's estimate on a known map
    /** the odometry with its turns' scale and its heading's drift found from the run's own
     *  echoes (mapping::calibrateOdometry): neither a map nor a reference needed, but the
     *  whole run, so the map is built at its end */
    Calibrated
};

struct MappingParams
{
    /** (Default=false) a mission builds a map from its sonars. */
    bool enabled{false};
    /** (Default=odometry) the poses that place the echoes. */
    PoseSource poses{PoseSource::Odometry};
    /** m (Default=50 mm) the built grid's cell. */
    double resolution{0.05};
    /** m (Default=3 m) echoes farther than this are left out: a far echo is more often a
     *  reflection than the nearest wall, its arc is wide and its noise large. On the office's
     *  exploration (marco bench mapping, ground truth) 3 m found 84.9 % of the walls on
     *  average over seeds 1-32 and 2.5 m 83.2 %; over seeds 1-16, 2 m 85.2 %, 2.5 m 85.4 %,
     *  3 m 86.6 %, 3.5 m 81.1 %, 4 m 84.8 %: a farther reach sees more of the floor, but lays
     *  more stray arcs. */
    double max_range{3.0};
    /** rad (Default=15 deg) the cone's full width as inserted: narrower than the transducer's
     *  25 deg, since an echo comes from the nearest surface in the cone and the arc across the
     *  whole of it falls mostly on free floor. */
    double cone_width{DEG2RAD(15.0)};
    /** m (Default=50 mm) the echo's arc is laid this far beyond the range read. MRPT frees the
     *  cone up to one cell short of the range and marks the cell the range falls in, so an
     *  echo read short by its noise (10 mm + 1 % of the range on the Pioneer's ring) marks the
     *  floor cell in front of a wall; laid a cell beyond, the face it marks is where the floor
     *  ends, up to a cell deep into what the echo came off. */
    double echo_offset{0.05};
    /** (Default=0.6) how far one echo moves a cell on its arc towards occupied (MRPT's
     *  maxOccupancyUpdateCertainty, 0.5 to 1): low, so that a wall is marked by the echoes
     *  that agree on it, not by one stray arc. */
    double occupied_certainty{0.6};
    /** (Default=0.7) how far one echo moves a cell inside its cone towards free (MRPT's
     *  maxFreenessUpdateCertainty, 0.5 to 1): more than towards occupied, so that the arcs
     *  an oblique echo lays on free floor are worn away by the beams that cross it. */
    double free_certainty{0.7};
    /** (Default=true) the map kept at the end (SonarMapper::finalMap) is laid again from the
     *  same echoes, each echo's arc marked only on the cells the first map holds occupied or
     *  unknown: an echo comes back from what is there, and the first map knows where that is
     *  better than one cone does. Where the first map explains no cell of the arc, it is
     *  marked across the cone (cone_width), as at first. On the office's exploration (marco
     *  bench mapping's 100 recorded runs and 100 more, seeds 101-200) it took the runs
     *  meeting both targets from 92 to 94 and 91 to 94 with true poses, and from 85 to 89 and
     *  82 to 87 calibrated. */
    bool refine_arcs{true};
    /** rad (Default=30 deg) the arc, across the sonar's axis, searched for the cells that
     *  explain an echo: the transducer's 25 deg cone and a little for the poses' error. In
     *  the trials 25 deg met the targets on 87 calibrated runs of the 100 and 35 deg on 86
     *  (30 deg: 89); 35 deg found more walls, but marked more floor. */
    double refined_arc_width{DEG2RAD(30.0)};
    /** (Default=0.4) a cell of the first map explains an echo when it is more likely occupied
     *  than this: unknown cells (0.5) do, free floor does not. */
    double explaining_occupancy{0.4};
    /** With poses = calibrated: the search for the odometry's turn scale (its max_range is
     *  this section's). */
    CalibrationParams calibration;

    template <class Self, class V>
    static void forEachField(Self& s, V& v)
    {
        using namespace core::file_unit;
        using core::Range;
        v("enabled", s.enabled, "Missions build a map from their sonars (true/false)");
        v("poses", s.poses,
          "The poses that place the echoes: odometry, ground_truth (a simulator's), localized "
          "(the sonar localiser's, on the mission's map) or calibrated (the odometry with its "
          "turns' scale and heading drift found from the run's echoes; the map is built at the "
          "run's end)");
        v("resolution_mm", s.resolution, "Cell of the built grid, mm", mm, Range{10, 1000});
        v("max_range_mm", s.max_range, "Echoes farther than this are left out, mm", mm,
          Range::aboveTo(0, 100000));
        v("cone_width_deg", s.cone_width, "The sonar cone's full width as inserted, deg", deg,
          Range::aboveTo(0, 180));
        v("echo_offset_mm", s.echo_offset,
          "The echo's arc is laid this far beyond the range read, mm", mm, Range{0, 1000});
        v("occupied_certainty", s.occupied_certainty,
          "How far one echo moves a cell on its arc towards occupied", Range::aboveTo(0.5, 1));
        v("free_certainty", s.free_certainty,
          "How far one echo moves a cell inside its cone towards free", Range::aboveTo(0.5, 1));
        v("refine_arcs", s.refine_arcs,
          "The map kept at the end is laid again, each echo's arc marked only where the first "
          "map holds it occupied or unknown (true/false)");
        v("refined_arc_width_deg", s.refined_arc_width,
          "refine_arcs: the arc searched for the cells that explain an echo, deg", deg,
          Range::aboveTo(0, 180));
        v("explaining_occupancy", s.explaining_occupancy,
          "refine_arcs: a first map's cell more likely occupied than this explains an echo",
          Range{0, 1});
        auto& c = s.calibration;
        v("calibration_max_turn_error_percent", c.max_turn_error,
          "poses = calibrated: the odometry's turn scale is searched within this of 1, %", percent,
          Range{0, 50});
        v("calibration_turn_step_percent", c.turn_step,
          "poses = calibrated: the finest step of that search, %", percent, Range::aboveTo(0, 10));
        v("calibration_cell_mm", c.cell,
          "poses = calibrated: the cells the echoes' spread is measured on, mm", mm,
          Range{1, 10000});
        v("calibration_arc_width_deg", c.arc_width,
          "poses = calibrated: an echo counts as its arc across this much of the cone, deg", deg,
          Range{0, 180});
        v("calibration_arc_points", c.arc_points,
          "poses = calibrated: points sampled along the arc", Range{1, 1000});
        v("calibration_piece_mm", c.piece,
          "poses = calibrated: the heading's drift is corrected over pieces of this much travel "
          "(0: not), mm",
          mm, Range{0, 1000000});
        v("calibration_piece_max_deg", c.max_piece_turn,
          "poses = calibrated: a piece's correction is searched within this, each way, deg", deg,
          Range{0, 90});
    }
    /** Throws core::ParamError for a value out of its range. */
    void validate() const;
};

/** "odometry", "ground_truth" or "localized". */
std::string poseSourceName(PoseSource p);

}  // namespace marco::mapping

MRPT_ENUM_TYPE_BEGIN(marco::mapping::PoseSource)
MRPT_FILL_ENUM_CUSTOM_NAME(marco::mapping::PoseSource::Odometry, "odometry");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::mapping::PoseSource::GroundTruth, "ground_truth");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::mapping::PoseSource::Localized, "localized");
MRPT_FILL_ENUM_CUSTOM_NAME(marco::mapping::PoseSource::Calibrated, "calibrated");
MRPT_ENUM_TYPE_END()
