// SPDX-License-Identifier: BSD-3-Clause
// Robots to and from MRPT rawlogs (the "observations" format, which rawlog-edit, RawLogViewer
// and every MRPT tool read).
//
// What a recording holds, one observation per change, stamped with the recording's start
// (wall clock) plus the robot's time since its first recorded state:
// - "ODOMETRY": CObservationOdometry, every odometry_period: pose, and wheel velocities as the
//   local twist (hasVelocities).
// - "SONAR": CObservationRange, one per firing time with the sonars that fired then, stamped
//   with it (sensorID = sonar number, sensorPose on the robot, sensedDistance; a reading with
//   no echo has sensedDistance = maxSensorDistance).
// - "GROUND_TRUTH": CObservationRobotPose (simulators only), with the odometry.
// - "BUMPERS": CObservationRange written when contact changes: measurements 0-4 are the front
//   bumper's segments and 5-9 the rear's (left to right), placed on the body's edge pointing
//   out; 10 and 11 are the left and right wheels' stall flags. A pressed segment or a stalled
//   wheel reads 0, otherwise maxSensorDistance (0.01 m).
// - "BATTERY": CObservationBatteryState, every battery_period (voltageMainRobotBattery, V).
// - "PTU": CObservationRawDAQ, the pan-tilt head when it moved (at most every odometry_period,
//   and once at rest): AIN_double = {pan, tilt} in rad and {pan, tilt} rates in rad/s, in that
//   order (positive left and up).
// - "CAMERA": CObservationImage, every frame recorded, with cameraPose the camera's pose on the
//   robot at that moment (the head's pan and tilt included) and cameraParams its intrinsics;
//   colour images are stored JPEG-compressed, as MRPT serialises them.
//
// Files are written uncompressed and flushed after every record, so a process killed while
// recording leaves a file readable up to its last complete record; readRawlog() reads such a
// file up to there and says so.
#pragma once

#include <marco/robot/FreshSonars.h>
#include <marco/robot/PanTilt.h>
#include <marco/robot/Robot.h>
#include <mrpt/img/CImage.h>
#include <mrpt/img/TCamera.h>
#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace marco::rawlog
{
struct RecorderParams
{
    double odometry_period{0.1};  //!< s between odometry records
    double battery_period{1.0};   //!< s between battery records
    double sonar_max_range{5.0};  //!< m: the robot's (RobotInfo::sonar_max_range)
    double sonar_cone{0.436};     //!< rad: the robot's (RobotInfo::sonar_cone)
};

class Recorder
{
public:
    /** Throws std::runtime_error naming the file when it cannot be created. */
    explicit Recorder(const std::string& path, const RecorderParams& params = {});
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;
    /** Writes what is new in this state since the last call. */
    void record(const robot::RobotState& state);
    /** The head's angles and rates at robot_time (s, the robot's clock), when they changed. */
    void recordHead(const robot::PanTiltState& head, double robot_time);
    /** One camera frame taken at robot_time (s, the robot's clock), from camera_on_robot (the
     *  camera's pose in the robot's frame, x forward, y left, z up; pan and tilt included). */
    void recordImage(const mrpt::img::CImage& image, const mrpt::poses::CPose3D& camera_on_robot,
                     const mrpt::img::TCamera& intrinsics, double robot_time,
                     const std::string& label = "CAMERA");
    std::size_t records() const { return m_records; }
    const std::string& path() const { return m_path; }

private:
    void write(const mrpt::serialization::CSerializable& obj);
    /** The record's timestamp; the first record of any kind starts the recording's clock. */
    mrpt::Clock::time_point stamp(double robot_time);

    std::string m_path;
    RecorderParams m_params;
    std::FILE* m_file;
    mrpt::Clock::time_point m_start;
    std::optional<double> m_firstTime;  //!< the robot's clock at the first record
    std::size_t m_records{0};
    double m_lastOdometry{-1e9}, m_lastBattery{-1e9};
    robot::FreshSonars m_freshSonars;
    std::optional<std::pair<robot::Bumpers, std::pair<bool, bool>>> m_contact;
    double m_lastHead{-1e9};
    std::optional<std::array<double, 4>> m_head;  //!< pan, tilt and their rates, last recorded
};

/** One record of a rawlog, flattened: an observation, or an odometry increment (the older
 *  action / sensory-frame format's CActionRobotMovement2D). */
struct Entry
{
    double time{0};  //!< s since the first record
    mrpt::obs::CObservation::Ptr observation;
    mrpt::obs::CAction::Ptr action;
};

/** What `rawlog-edit --info` says of one sensor: the records of one label and class. */
struct SensorStats
{
    std::string label;       //!< the observation's sensorLabel ("" for actions and unlabelled ones)
    std::string class_name;  //!< "CObservationOdometry", "CActionRobotMovement2D", ...
    std::size_t count{0};
    std::size_t stamped{0};    //!< of them with a timestamp
    double first{0}, last{0};  //!< s, UNIX time of the earliest and latest stamped ones

    /** Hz, as rawlog-edit: (stamped - 1) / (last - first); 0 with fewer than 2 or no span. */
    double rate() const;
};

struct ReadResult
{
    std::vector<Entry> entries;                 //!< in file order
    std::map<std::string, std::size_t> counts;  //!< per class name
    std::size_t records{0};                     //!< top-level objects read
    double duration{0};                         //!< s from the first to the last timestamp
    double first_time{0}, last_time{0};  //!< s, UNIX time of the earliest and latest (0: none)
    std::vector<SensorStats> sensors;    //!< by label, then class
    /** Set when the file ended inside a record (or held something that is not a rawlog):
     *  everything before it is in entries. */
    std::optional<std::string> error;
};

/** The log holds odometry: CObservationOdometry records or CActionRobotMovement2D increments. */
bool hasOdometry(const ReadResult& log);

/** Reads a rawlog of either format, plain or gzipped. Throws core::InputError when the file
 *  cannot be opened; a damaged tail is reported in the result, not thrown. */
ReadResult readRawlog(const std::string& path);

}  // namespace marco::rawlog
