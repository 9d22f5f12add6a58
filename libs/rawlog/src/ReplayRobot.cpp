// SPDX-License-Identifier: BSD-3-Clause
#include <marco/rawlog/ReplayRobot.h>
#include <marco/robot/Pioneer2DX.h>
#include <marco/robot/Robot.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationBatteryState.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marco::rawlog
{
ReplayRobot::ReplayRobot(ReadResult log, double speed, double max_gap_s)
    : m_log(std::move(log)), m_speed(speed), m_allAtOnce(speed == 0)
{
    setSpeed(speed);
    if (!(max_gap_s > 0))
    {
        throw std::invalid_argument("the longest gap played must be positive");
    }
    // in time order (a record stamped years out of order must not hold the others back), each
    // silence capped
    auto& entries = m_log.entries;
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.time < b.time; });
    double previous = entries.empty() ? 0 : entries.front().time, played = 0;
    for (Entry& e : entries)
    {
        const double silence = e.time - previous;
        if (silence > max_gap_s)
        {
            m_gaps.push_back({previous, e.time});
        }
        played += std::min(silence, max_gap_s);
        previous = e.time;
        e.time = played;
    }
    m_log.duration = played;
    m_state.connection = robot::ConnectionState::Connected;
    const auto poses = robot::pioneer2dx::sonarPoses();
    for (int id = 0; id < robot::pioneer2dx::kSonarCount; ++id)
    {
        m_state.sonars.push_back({id, poses[static_cast<std::size_t>(id)],
                                  robot::pioneer2dx::kSonarMaxRange, false, -1});
    }
    for (const Entry& e : entries)
    {
        if (e.action && std::dynamic_pointer_cast<mrpt::obs::CActionRobotMovement2D>(e.action))
        {
            break;  // increments start from zero
        }
        if (const auto odo =
                std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(e.observation))
        {
            m_firstRecorded = odo->odometry.asTPose();
            break;
        }
    }
    m_recorded = m_firstRecorded;
    m_state.odometry = m_recorded;
    m_initial = m_state;
    if (m_log.error)
    {
        m_events.push_back({0, robot::RobotEventKind::ProtocolError, *m_log.error});
    }
}

robot::RobotInfo ReplayRobot::info() const
{
    robot::RobotInfo i;
    i.name = "replay";
    i.type = "rawlog";
    i.sonar_poses = robot::pioneer2dx::sonarPoses();
    return i;
}

void ReplayRobot::resetOdometry(const mrpt::math::TPose2D& pose)
{
    m_frame = robot::odometryFrame(pose, m_recorded);
    m_state.odometry = m_frame + m_recorded;
}

std::vector<robot::RobotEvent> ReplayRobot::takeEvents()
{
    std::vector<robot::RobotEvent> out;
    out.swap(m_events);
    return out;
}

void ReplayRobot::apply(const Entry& e)
{
    const auto moveTo = [&](const mrpt::math::TPose2D& recorded)
    {
        if (m_haveOdometry)
        {
            m_path += std::hypot(recorded.x - m_recorded.x, recorded.y - m_recorded.y);
        }
        m_haveOdometry = true;
        m_recorded = recorded;
        m_state.odometry = m_frame + m_recorded;
    };
    if (e.action)
    {
        if (const auto move =
                std::dynamic_pointer_cast<mrpt::obs::CActionRobotMovement2D>(e.action))
        {
            // the raw odometry increment, or, when the motion was estimated otherwise (scan
            // matching), the estimate's mean
            mrpt::math::TPose2D step = move->rawOdometryIncrementReading.asTPose();
            if (step == mrpt::math::TPose2D() && move->poseChange.get_ptr())
            {
                step = move->poseChange->getMeanVal().asTPose();
            }
            moveTo(m_recorded + step);
        }
        return;
    }
    const auto& o = e.observation;
    if (const auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(o))
    {
        moveTo(odo->odometry.asTPose());
        if (odo->hasVelocities)
        {
            m_state.velocity = odo->velocityLocal.vx;
            m_state.rotational_velocity = odo->velocityLocal.omega;
        }
    }
    else if (const auto range = std::dynamic_pointer_cast<mrpt::obs::CObservationRange>(o))
    {
        if (range->sensorLabel == "BUMPERS")
        {
            robot::Bumpers b;
            for (const auto& m : range->sensedData)
            {
                const bool on = m.sensedDistance <= 0;
                if (m.sensorID < 5)
                {
                    b.front |= static_cast<std::uint8_t>(on << m.sensorID);
                }
                else if (m.sensorID < 10)
                {
                    b.rear |= static_cast<std::uint8_t>(on << (m.sensorID - 5));
                }
                else
                {
                    (m.sensorID == 10 ? m_state.left_stalled : m_state.right_stalled) = on;
                }
            }
            m_state.bumpers = b;
            return;
        }
        for (const auto& m : range->sensedData)
        {
            if (m.sensorID >= m_state.sonars.size())
            {
                m_state.sonars.resize(m.sensorID + 1u);
            }
            auto& r = m_state.sonars[m.sensorID];
            r.id = m.sensorID;
            r.sensor_pose = {m.sensorPose.x, m.sensorPose.y, m.sensorPose.yaw};
            r.range = m.sensedDistance;
            r.echo = m.sensedDistance < range->maxSensorDistance - 1e-6;
            r.time = e.time;
        }
    }
    else if (const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o))
    {
        m_scan = scan;
        ++m_scans;
    }
    else if (const auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(o))
    {
        m_state.ground_truth = mrpt::poses::CPose2D(gt->pose.mean).asTPose();
    }
    else if (const auto bat = std::dynamic_pointer_cast<mrpt::obs::CObservationBatteryState>(o))
    {
        m_state.battery = bat->voltageMainRobotBattery;
    }
    else if (const auto image = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(o))
    {
        m_image = image;
        ++m_images;
    }
    else if (const auto daq = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(o);
             daq && daq->sensorLabel == "PTU" && daq->AIN_double.size() >= 4)
    {
        robot::PanTiltState h;
        h.connection = robot::ConnectionState::Connected;
        h.pan.position = daq->AIN_double[0];
        h.tilt.position = daq->AIN_double[1];
        h.pan.velocity = daq->AIN_double[2];
        h.tilt.velocity = daq->AIN_double[3];
        m_head = h;
    }
}

void ReplayRobot::setSpeed(double speed)
{
    if (!(speed >= 0 && std::isfinite(speed)))
    {
        throw std::invalid_argument("the replay speed must be a number, 0 or more (got " +
                                    std::to_string(speed) + ")");
    }
    m_speed = speed;
}

void ReplayRobot::seek(double t_s)
{
    if (!std::isfinite(t_s))
    {
        throw std::invalid_argument("a replay cannot seek to " + std::to_string(t_s) + " s");
    }
    const double t = std::clamp(t_s, 0.0, m_log.duration);
    if (t < m_clock)
    {
        // from the first record again: everything that playing gathered, undone
        m_state = m_initial;
        m_recorded = m_firstRecorded;
        m_state.odometry = m_frame + m_recorded;
        m_haveOdometry = false;
        m_scan.reset();
        m_image.reset();
        m_head.reset();
        m_scans = m_images = 0;
        m_path = 0;
        m_next = 0;
    }
    m_clock = t;
    m_allAtOnce = false;
    playToClock();
}

void ReplayRobot::playToClock()
{
    while (m_next < m_log.entries.size() && m_log.entries[m_next].time <= m_clock + 1e-9)
    {
        apply(m_log.entries[m_next]);
        ++m_next;
    }
    m_state.time = m_clock;
    m_state.ended = finished();
}

robot::RobotState ReplayRobot::update(double dt)
{
    if (!m_paused)
    {
        m_clock = m_allAtOnce ? m_log.duration : std::min(m_clock + dt * m_speed, m_log.duration);
        m_allAtOnce = false;
    }
    playToClock();
    return m_state;
}

}  // namespace marco::rawlog
