// SPDX-License-Identifier: BSD-3-Clause
#include <marco/rawlog/Rawlog.h>
#include <marco/robot/Pioneer2DX.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservationBatteryState.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace marco::rawlog
{
namespace dx = robot::pioneer2dx;

Recorder::Recorder(const std::string& path, const RecorderParams& params)
    : m_path(path),
      m_params(params),
      m_file(std::fopen(path.c_str(), "wb")),
      m_start(mrpt::Clock::now())
{
    if (!m_file)
    {
        throw std::runtime_error(path + ": cannot create the rawlog");
    }
}

Recorder::~Recorder()
{
    if (m_file)
    {
        std::fclose(m_file);
    }
}

mrpt::Clock::time_point Recorder::stamp(double robot_time)
{
    if (!m_firstTime)
    {
        m_firstTime = robot_time;
    }
    const double since = robot_time - *m_firstTime;
    return m_start +
           std::chrono::round<mrpt::Clock::duration>(std::chrono::duration<double>(since));
}

void Recorder::write(const mrpt::serialization::CSerializable& obj)
{
    // serialised whole, then handed to the system at once: a killed recorder loses at most the
    // record it was writing (MRPT's file stream buffers and cannot be flushed)
    mrpt::io::CMemoryStream buffer;
    auto arch = mrpt::serialization::archiveFrom(buffer);
    arch << obj;
    const auto size = static_cast<std::size_t>(buffer.getTotalBytesCount());
    if (std::fwrite(buffer.getRawBufferData(), 1, size, m_file) != size || std::fflush(m_file) != 0)
    {
        throw std::runtime_error(m_path + ": cannot write the rawlog (disk full?)");
    }
    ++m_records;
}

void Recorder::record(const robot::RobotState& s)
{
    const auto t = stamp(s.time);
    if (s.time - m_lastOdometry >= m_params.odometry_period - 1e-9)
    {
        m_lastOdometry = s.time;
        mrpt::obs::CObservationOdometry odo;
        odo.sensorLabel = "ODOMETRY";
        odo.timestamp = t;
        odo.odometry = mrpt::poses::CPose2D(s.wheels());
        odo.hasVelocities = true;
        odo.velocityLocal = mrpt::math::TTwist2D(s.velocity, 0, s.rotational_velocity);
        write(odo);
        if (s.ground_truth)
        {
            mrpt::obs::CObservationRobotPose gt;
            gt.sensorLabel = "GROUND_TRUTH";
            gt.timestamp = t;
            gt.pose.mean = mrpt::poses::CPose3D(mrpt::poses::CPose2D(*s.ground_truth));
            write(gt);
        }
    }

    // the sonars that fired since the last record, one record per firing time: a reading is
    // stamped when its sonar fired, so a replay places it where the robot was then
    for (const auto& [time, readings] : m_freshSonars.take(s))
    {
        mrpt::obs::CObservationRange sonar;
        sonar.sensorLabel = "SONAR";
        sonar.timestamp = stamp(time);
        sonar.minSensorDistance = static_cast<float>(dx::kSonarMinRange);
        sonar.maxSensorDistance = static_cast<float>(m_params.sonar_max_range);
        sonar.sensorConeApperture = static_cast<float>(m_params.sonar_cone);
        for (const auto& r : readings)
        {
            mrpt::obs::CObservationRange::TMeasurement m;
            m.sensorID = static_cast<std::uint16_t>(r.id);
            m.sensorPose =
                mrpt::math::TPose3D(r.sensor_pose.x, r.sensor_pose.y, 0, r.sensor_pose.phi, 0, 0);
            m.sensedDistance = static_cast<float>(r.echo ? r.range : m_params.sonar_max_range);
            sonar.sensedData.push_back(m);
        }
        write(sonar);
    }

    // contact, when it changes
    const auto contact = std::make_pair(s.bumpers, std::make_pair(s.left_stalled, s.right_stalled));
    if (!m_contact || !(m_contact->first == contact.first) || m_contact->second != contact.second)
    {
        m_contact = contact;
        mrpt::obs::CObservationRange b;
        b.sensorLabel = "BUMPERS";
        b.timestamp = t;
        b.minSensorDistance = 0;
        b.maxSensorDistance = 0.01f;
        b.sensorConeApperture = static_cast<float>(mrpt::DEG2RAD(36.0));
        for (int k = 0; k < 2 * dx::kBumperSegments + 2; ++k)
        {
            mrpt::obs::CObservationRange::TMeasurement m;
            m.sensorID = static_cast<std::uint16_t>(k);
            bool on = false;
            if (k < 2 * dx::kBumperSegments)
            {
                const bool front = k < dx::kBumperSegments;
                const int seg = k % dx::kBumperSegments;
                const double y = 0.5 * dx::kWidth - (seg + 0.5) * dx::kWidth / dx::kBumperSegments;
                m.sensorPose = mrpt::math::TPose3D(front ? dx::kBodyFront : dx::kBodyRear, y, 0,
                                                   front ? 0 : M_PI, 0, 0);
                on = ((front ? s.bumpers.front : s.bumpers.rear) >> seg) & 1u;
            }
            else
            {
                on = k == 2 * dx::kBumperSegments ? s.left_stalled : s.right_stalled;
            }
            m.sensedDistance = on ? 0.0f : b.maxSensorDistance;
            b.sensedData.push_back(m);
        }
        write(b);
    }

    if (s.time - m_lastBattery >= m_params.battery_period - 1e-9)
    {
        m_lastBattery = s.time;
        mrpt::obs::CObservationBatteryState bat;
        bat.sensorLabel = "BATTERY";
        bat.timestamp = t;
        bat.voltageMainRobotBattery = s.battery;
        bat.voltageMainRobotBatteryIsValid = true;
        write(bat);
    }
}

void Recorder::recordHead(const robot::PanTiltState& head, double robot_time)
{
    const std::array<double, 4> now{head.pan.position, head.tilt.position, head.pan.velocity,
                                    head.tilt.velocity};
    const bool moving = now[2] != 0 || now[3] != 0;
    if (m_head &&
        (*m_head == now || (moving && robot_time - m_lastHead < m_params.odometry_period - 1e-9)))
    {
        return;  // unchanged, or moving and recorded a moment ago (coming to rest is written)
    }
    mrpt::obs::CObservationRawDAQ daq;
    daq.sensorLabel = "PTU";
    daq.timestamp = stamp(robot_time);
    daq.AIN_channel_count = 4;
    daq.AIN_double.assign(now.begin(), now.end());
    write(daq);
    m_head = now;
    m_lastHead = robot_time;
}

void Recorder::recordImage(const mrpt::img::CImage& image,
                           const mrpt::poses::CPose3D& camera_on_robot,
                           const mrpt::img::TCamera& intrinsics, double robot_time,
                           const std::string& label)
{
    // colour frames go in as JPEG (MRPT's default is raw: 900 KB a VGA frame); a process-wide
    // setting of MRPT's, and the recorder is what serialises images here
    mrpt::img::CImage::DISABLE_JPEG_COMPRESSION(false);
    mrpt::obs::CObservationImage obs;
    obs.sensorLabel = label;
    obs.timestamp = stamp(robot_time);
    obs.cameraPose = camera_on_robot;
    obs.cameraParams = intrinsics;
    obs.image = image.makeShallowCopy();
    write(obs);
}

}  // namespace marco::rawlog
