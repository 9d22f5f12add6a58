// SPDX-License-Identifier: BSD-3-Clause
// One robot interface for the simulator, the Pioneer protocol client and rawlog replay.
// SI units throughout (m, rad, s); the Pioneer backends convert to mm and degrees
// at their boundary. Time is the robot's own clock and only moves in update(), so a simulated
// robot runs as fast as the caller steps it and tests never sleep.
//
// Bad command arguments (one rule for every implementation): commands never throw. A number
// that is not finite, or a pose beyond kMaxCoordinate, is refused: the command is dropped (the
// previous one on its channel stands) and a RobotEvent of kind CommandRefused names the command
// and the value. Finite values beyond what the robot can do are clamped to its limits (speeds,
// accelerations) or wrapped (headings); a distance a Pioneer cannot be sent in one MOVE
// (±32.767 m) is refused. So nothing a caller or the network says puts NaN into a pose.
#pragma once

#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace marco::robot
{
enum class ConnectionState
{
    Disconnected,  //!< never connected, or closed on purpose
    Connecting,
    Connected,
    Lost  //!< was connected; the link went silent or broke
};

std::string connectionStateName(ConnectionState s);

struct SonarReading
{
    int id{0};
    mrpt::math::TPose2D sensor_pose;  //!< on the robot: x forward, y left (m), heading (rad)
    double range{0};                  //!< m (the maximum range when no echo came back)
    bool echo{false};                 //!< false: nothing answered within the range
    double time{0};                   //!< s, robot clock, when it fired
};

/** Contact switches: bit i of a ring is its i-th segment, counted from the robot's left
 *  (the Pioneer 2-DX has 5 per ring). */
struct Bumpers
{
    std::uint8_t front{0}, rear{0};
    bool any() const { return front != 0 || rear != 0; }
    bool operator==(const Bumpers& o) const { return front == o.front && rear == o.rear; }
};

struct RobotState
{
    double time{0};                //!< s, robot clock (simulated time when simulated)
    mrpt::math::TPose2D odometry;  //!< the robot's dead reckoning: m, m, rad
    /** When `odometry` is a localiser's estimate (localize::LocalizedRobot): the wheels' own
     *  dead reckoning, which rawlogs record. */
    std::optional<mrpt::math::TPose2D> wheel_odometry;
    /** The wheels' own dead reckoning: wheel_odometry when there is one, else odometry. */
    mrpt::math::TPose2D wheels() const { return wheel_odometry.value_or(odometry); }
    /** With wheel_odometry: the localiser's particles have converged (it is localised) rather
     *  than spread (it is lost). */
    std::optional<bool> estimate_converged;
    double velocity{0};                    //!< m/s forward, from the wheels
    double rotational_velocity{0};         //!< rad/s anticlockwise, from the wheels
    double left_wheel{0}, right_wheel{0};  //!< m/s
    std::vector<SonarReading> sonars;      //!< the latest reading of each sonar, index = id
    Bumpers bumpers;
    bool left_stalled{false}, right_stalled{false};
    double battery{0};  //!< V
    bool motors_enabled{false};
    bool sonars_enabled{false};
    ConnectionState connection{ConnectionState::Disconnected};
    /** Simulators only: where it really is, in the world's frame (in process, or from a
     *  simulator's SIMSTAT over the Pioneer protocol). */
    std::optional<mrpt::math::TPose2D> ground_truth;
    /** Simulators that count them: the body's contacts with the world so far. */
    std::optional<std::uint64_t> collisions;
    /** A replay has played all of its recording: nothing more will happen. */
    bool ended{false};
};

/** What a robot can do beyond the commands every robot takes: asked instead of finding out
 *  what kind of robot it is. */
struct RobotCapabilities
{
    bool simulated{false};          //!< a simulator: state().ground_truth is where it really is
    bool placeable{false};          //!< placeAt() can put it elsewhere
    bool driven{true};              //!< commands move it (a replay only plays what was recorded)
    bool ends{false};               //!< it comes to an end by itself (a replay): state().ended
    bool counts_collisions{false};  //!< state().collisions counts its body's contacts
    /** Its clock moves by update()'s dt and nothing else (a simulator in this process, a
     *  replay), so it runs as fast as it is stepped; a connection's moves with the wall. */
    bool clock_stepped{false};
};

/** Speed and acceleration limits the robot's own controller applies (SI). */
struct MotionLimits
{
    double max_velocity{0.75};             //!< m/s
    double max_rotational_velocity{2.0};   //!< rad/s
    double acceleration{0.3};              //!< m/s²
    double deceleration{0.3};              //!< m/s²
    double rotational_acceleration{1.75};  //!< rad/s²
    double rotational_deceleration{1.75};  //!< rad/s²
};

struct RobotInfo
{
    std::string name, type, subtype;  //!< as the robot reports them ("MARCO", "Pioneer", "p2dx")
    std::vector<mrpt::math::TPose2D> sonar_poses;  //!< on the robot, index = sonar id
    double sonar_max_range{5.0};                   //!< m
    double sonar_cone{0.436};                      //!< rad, full width of a sonar's cone (25 deg)
    MotionLimits limits;                           //!< the current ones
    double top_velocity{1.6};                      //!< m/s: max_velocity cannot exceed it
};

enum class RobotEventKind
{
    Connected,
    Disconnected,
    ConnectionLost,
    Bumped,
    Stalled,
    MotorsEnabled,
    MotorsDisabled,
    LowBattery,
    ProtocolError,  //!< bad bytes from the link: counted and dropped
    CommandRefused  //!< a command with an argument that is not finite or out of range: dropped
};

/** m: poses (odometry, placement) farther than this (1000 km) from the origin are refused. */
constexpr double kMaxCoordinate = 1e6;

/** The largest magnitude of a robot command's argument (mm/s, deg/s, mm, deg): what the
 *  Pioneer protocol's argument carries, a sign and 15 bits. */
constexpr int kMaxCommandArgument = 32767;

/** Why a command with these arguments is refused: "" when all are finite numbers, else the
 *  command and its values ("setVelocity(nan)"). */
std::string refusal(const std::string& command, std::initializer_list<double> values);
/** As refusal(), for a pose: also refused beyond kMaxCoordinate. */
std::string refusal(const std::string& command, const mrpt::math::TPose2D& pose);

/** For a robot whose own odometry reads `odometry`: the frame F with F ⊕ odometry = pose. What
 *  resetOdometry(pose) keeps, so that the robot's later readings, composed onto F, count on
 *  from `pose`. */
mrpt::math::TPose2D odometryFrame(const mrpt::math::TPose2D& pose,
                                  const mrpt::math::TPose2D& odometry);

std::string eventKindName(RobotEventKind k);

struct RobotEvent
{
    double time{0};  //!< s, robot clock
    RobotEventKind kind{RobotEventKind::Connected};
    std::string message;
};

/** A differential-drive robot with a sonar ring, commanded like a Pioneer: two independent
 *  channels, translation (a velocity, or a distance to move) and rotation (a velocity, or a
 *  heading to reach), each under the robot's own acceleration limits. A new command on a
 *  channel replaces the previous one on that channel only. */
class Robot
{
public:
    virtual ~Robot() = default;

    virtual RobotInfo info() const = 0;
    /** A real robot's by default: driven, nothing more. */
    virtual RobotCapabilities capabilities() const { return {}; }

    // translation channel
    virtual void setVelocity(double mps) = 0;
    virtual void move(double distance_m) = 0;
    // rotation channel
    virtual void setRotationalVelocity(double radps) = 0;
    virtual void setHeading(double rad) = 0;       //!< absolute, in the odometric frame
    virtual void setDeltaHeading(double rad) = 0;  //!< relative to the current heading
    // both
    virtual void setWheelVelocities(double left_mps, double right_mps) = 0;
    virtual void stop() = 0;           //!< decelerate both channels to rest
    virtual void emergencyStop() = 0;  //!< stop at once, as hard as the motors allow
    virtual void setLimits(const MotionLimits& limits) = 0;

    virtual void enableMotors(bool on) = 0;
    virtual void enableSonars(bool on) = 0;
    virtual void resetOdometry(const mrpt::math::TPose2D& pose = {}) = 0;
    /** Puts a simulated robot at `pose` in the world's frame, as one picks it up and sets it
     *  down: the odometry does not notice (MobileSim's SIM_SET_POSE). False when it cannot be
     *  placed: a real robot or a replay (the default), or a pose refused or where the robot's
     *  body does not fit. Over the network the placement takes a round trip: state()'s
     *  ground_truth shows the robot there once the simulator has done it. */
    virtual bool placeAt(const mrpt::math::TPose2D& pose)
    {
        (void)pose;
        return false;
    }

    /** Lets time pass: a simulator advances dt seconds; a connection handles what has
     *  arrived, waiting at most dt seconds for it; a replay plays dt seconds of its log.
     *  Returns the state afterwards. */
    virtual RobotState update(double dt) = 0;
    virtual RobotState state() const = 0;
    /** The events since the last call, oldest first. */
    virtual std::vector<RobotEvent> takeEvents() = 0;
};

}  // namespace marco::robot
