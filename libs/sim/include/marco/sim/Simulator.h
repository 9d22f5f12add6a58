// SPDX-License-Identifier: BSD-3-Clause
// A simulated Pioneer 2-DX in a world of any map format: headless, fixed-step and
// deterministic for a seed, far faster than real time.
//
// - Kinematics: MRPT's CVehicleSimul_DiffDriven integrates the ground truth (its own
//   odometry errors off: MRPT adds them to the ground truth, not to the odometry);
//   MotionControl turns commands into speeds.
// - Odometry: dead reckoning of the true wheel motion with a systematic scale error on
//   distance and turn and random walks on both (SimParams), kept apart from the ground truth.
// - Sonars: the 16 of the 2-DX ring; every sonar_period one transducer of each ring fires,
//   in ring order (a ring's cycle: 8 periods). The cone: a fan of MRPT's grid rays
//   (COccupancyGridMap2D::simulateScanRay) at most 1 degree apart, the nearest hit answering
//   (MRPT's sonarSimulator drops a reading whose first ray misses), then range noise, lost
//   echoes off surfaces met at a grazing angle, and the odd multi-bounce reading that comes
//   back too long.
// - Contact: the robot's body (the 2-DX's 44 x 38 cm rectangle) never overlaps an obstacle
//   cell: a step that would is cut short where the body still fits (bisection), the robot
//   stops there, the bumper segments that touch are set, and the wheels stall while they are
//   commanded. Movable objects (code 003) can be moved while it runs.
#pragma once

#include <marco/map/DistanceField.h>
#include <marco/map/Rasterizer.h>
#include <marco/map/World.h>
#include <marco/robot/Robot.h>
#include <marco/sim/MotionControl.h>
#include <marco/sim/SimParams.h>

#include <memory>
#include <random>

namespace mrpt::kinematics
{
class CVehicleSimul_DiffDriven;
}

namespace marco::sim
{
class Simulator final : public robot::Robot
{
public:
    /** start: the robot's true pose; by default the world's start pose, else the origin.
     *  Throws core::ParamError for bad parameters and std::invalid_argument when the world
     *  cannot be drawn. */
    explicit Simulator(map::World world, const SimParams& params = {},
                       std::optional<mrpt::math::TPose2D> start = std::nullopt);
    ~Simulator() override;

    robot::RobotInfo info() const override;
    /** Simulated, placeable, counting its collisions. */
    robot::RobotCapabilities capabilities() const override
    {
        return {/*simulated=*/true,
                /*placeable=*/true,
                /*driven=*/true,
                /*ends=*/false,
                /*counts_collisions=*/true,
                /*clock_stepped=*/true};
    }
    void setVelocity(double mps) override;
    void move(double distance_m) override;
    void setRotationalVelocity(double radps) override;
    void setHeading(double rad) override;
    void setDeltaHeading(double rad) override;
    void setWheelVelocities(double left_mps, double right_mps) override;
    void stop() override;
    void emergencyStop() override;
    void setLimits(const robot::MotionLimits& limits) override;
    void enableMotors(bool on) override;
    void enableSonars(bool on) override;
    void resetOdometry(const mrpt::math::TPose2D& pose = {}) override;
    /** The robot's true pose, where its body fits (the odometry does not notice). */
    bool placeAt(const mrpt::math::TPose2D& pose) override;
    robot::RobotState update(double dt) override;
    robot::RobotState state() const override;
    std::vector<robot::RobotEvent> takeEvents() override;

    // simulator only
    const mrpt::math::TPose2D& groundTruth() const;
    /** Puts the robot somewhere else (the odometry does not notice). */
    void setGroundTruth(const mrpt::math::TPose2D& pose);
    /** Moves a movable object (code 003) of the world; false when there is none by that name. */
    bool moveObject(const std::string& name, const mrpt::math::TPose2D& pose);
    const map::World& world() const { return m_world; }
    const mrpt::maps::COccupancyGridMap2D& grid() const { return m_raster.grid; }
    /** The grid's obstacle cells (free probability below map::DistanceField::kObstacleBelow;
     *  beyond the grid is an obstacle) and every cell's distance to them: the field the
     *  contact test uses, for measuring clearance by the same obstacles. Moving an object
     *  makes a new one; a field handed out before stays as it was. */
    std::shared_ptr<const map::DistanceField> distanceField() const { return m_field; }
    /** Steps that ended in contact, and how many separate contacts began. */
    std::uint64_t contactSteps() const { return m_contactSteps; }
    std::uint64_t collisions() const { return m_collisions; }
    const SimParams& params() const { return m_params; }
    /** Whether the robot's body at `pose` would overlap an obstacle cell. */
    bool bodyCollides(const mrpt::math::TPose2D& pose) const;

private:
    void rasterizeWorld();
    void stepOnce(double h);
    void fireSonar(int id);
    /** Contact points of the body at `pose` with obstacle cells, in the robot's frame. */
    std::vector<mrpt::math::TPoint2D> contacts(const mrpt::math::TPose2D& pose,
                                               bool first_only) const;
    void event(robot::RobotEventKind kind, std::string message);
    /** True when `why` is empty, else a CommandRefused event. */
    bool accepted(const std::string& why);

    map::World m_world;
    SimParams m_params;
    map::Raster m_raster;
    std::shared_ptr<const map::DistanceField> m_field;  //!< of m_raster.grid
    std::unique_ptr<mrpt::kinematics::CVehicleSimul_DiffDriven> m_vehicle;
    MotionControl m_control;
    std::mt19937_64 m_rng;
    std::vector<mrpt::math::TPose2D> m_sonarPoses;

    double m_time{0};
    double m_pending{0};       //!< time asked for but not yet stepped (less than one step)
    double m_vehicleClock{0};  //!< the time the MRPT vehicle should have integrated
    mrpt::math::TPose2D m_odometry;
    double m_distanceErrorRate{0}, m_headingErrorRate{0};  //!< odometry error per m travelled
    double m_noiseChunkLeft{0};                            //!< m until they are drawn again
    MotionControl::Speeds m_speeds;                        //!< what the wheels do now
    std::vector<robot::SonarReading> m_sonars;
    std::vector<mrpt::math::TPoint2D> m_fanHits;  //!< scratch of fireSonar
    std::vector<double> m_fanRanges;
    double m_nextFiring{0};
    int m_ringIndex{0};
    robot::Bumpers m_bumpers;
    bool m_stalled{false};
    bool m_motors{true};
    bool m_sonarsOn{true};
    double m_battery{13.0};
    bool m_lowBatteryReported{false};
    std::uint64_t m_contactSteps{0}, m_collisions{0};
    std::vector<robot::RobotEvent> m_events;
};

}  // namespace marco::sim
