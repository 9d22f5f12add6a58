// SPDX-License-Identifier: BSD-3-Clause
// A robot whose odometry is the localiser's estimate on the map: whatever steers by
// RobotState::odometry (the followers, the behaviours, the navigator) steers by where the robot
// is, not where its wheels think it is. The wheels' own odometry stays in
// RobotState::wheel_odometry (rawlogs record it); the commands pass through, an absolute
// heading turned from the map's frame into the wheels'.
//
//   localize::LocalizedRobot robot(sim, raster, params);
//   robot.resetOdometry(start);      // the wheels' frame is the map's; tracking starts there
//   navigator::ControlLoop loop(robot, ...);
//
// It can also stand switched off, passing the inner robot through untouched, and be switched
// on and off while whatever steers by it runs (the navigator window's session):
//   localize::LocalizedRobot robot(sim);          // off
//   robot.localize(raster, params, pose);         // tracking from pose (none: global)
//   robot.stopLocalizing();
#pragma once

#include <marco/localize/Localizer.h>
#include <marco/robot/Robot.h>

#include <memory>
#include <optional>

namespace marco::localize
{
class LocalizedRobot final : public robot::Robot
{
public:
    /** inner outlives this; tracking from inner's odometry. Throws core::ParamError for bad
     *  params. */
    LocalizedRobot(robot::Robot& inner, const map::Raster& raster,
                   const LocalizeParams& params = {});
    /** Switched off: inner passed through until localize(). */
    explicit LocalizedRobot(robot::Robot& inner) : m_inner(inner) {}

    /** Switched on (again), on raster: tracking from pose, in the map's frame (none: global
     *  localisation, particles over the free space). Throws core::ParamError for bad params;
     *  it is then as it was. */
    void localize(const map::Raster& raster, const LocalizeParams& params,
                  const std::optional<mrpt::math::TPose2D>& pose);
    /** Switched off: the inner robot passed through. */
    void stopLocalizing() { m_localizer.reset(); }
    bool localizing() const { return m_localizer != nullptr; }

    robot::RobotInfo info() const override { return m_inner.info(); }
    robot::RobotCapabilities capabilities() const override { return m_inner.capabilities(); }
    void setVelocity(double mps) override { m_inner.setVelocity(mps); }
    void move(double distance_m) override { m_inner.move(distance_m); }
    void setRotationalVelocity(double radps) override { m_inner.setRotationalVelocity(radps); }
    /** rad, in the map's frame: turned into the wheels' frame by the estimate's correction
     *  (passed through when off). */
    void setHeading(double rad) override;
    void setDeltaHeading(double rad) override { m_inner.setDeltaHeading(rad); }
    void setWheelVelocities(double left_mps, double right_mps) override
    {
        m_inner.setWheelVelocities(left_mps, right_mps);
    }
    void stop() override { m_inner.stop(); }
    void emergencyStop() override { m_inner.emergencyStop(); }
    void setLimits(const robot::MotionLimits& limits) override { m_inner.setLimits(limits); }
    void enableMotors(bool on) override { m_inner.enableMotors(on); }
    void enableSonars(bool on) override { m_inner.enableSonars(on); }
    /** The wheels' odometry is reset to pose, and tracking (when on) starts from it. */
    void resetOdometry(const mrpt::math::TPose2D& pose = {}) override;
    bool placeAt(const mrpt::math::TPose2D& pose) override { return m_inner.placeAt(pose); }
    /** The inner robot's state, its sonars fed to the localiser, odometry the estimate (when
     *  on; else the inner state as it is). */
    robot::RobotState update(double dt) override;
    robot::RobotState state() const override { return localized(m_inner.state()); }
    std::vector<robot::RobotEvent> takeEvents() override { return m_inner.takeEvents(); }

    /** The localiser, while on (else null). */
    const Localizer* localizer() const { return m_localizer.get(); }
    Localizer* localizer() { return m_localizer.get(); }
    robot::Robot& inner() { return m_inner; }

private:
    robot::RobotState localized(robot::RobotState s) const;

    robot::Robot& m_inner;
    std::unique_ptr<Localizer> m_localizer;
};

}  // namespace marco::localize
