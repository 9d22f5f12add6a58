// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <marco/connect/RobotAddress.h>
#include <marco/core/Diagnostic.h>

using namespace marco::connect;

TEST(RobotAddress, EveryForm)
{
    EXPECT_EQ(parseRobotAddress("sim").kind, RobotAddress::Kind::Sim);
    EXPECT_EQ(parseRobotAddress("sim:maps/office.map").map, "maps/office.map");
    const auto tcp = parseRobotAddress("tcp://localhost:8102");
    EXPECT_EQ(tcp.kind, RobotAddress::Kind::Tcp);
    EXPECT_EQ(tcp.host, "localhost");
    EXPECT_EQ(tcp.port, 8102);
    EXPECT_EQ(parseRobotAddress("tcp://10.0.0.5").port, 8101) << "MobileSim's port by default";
    const auto serial = parseRobotAddress("serial:///dev/ttyS0?baud=38400");
    EXPECT_EQ(serial.kind, RobotAddress::Kind::Serial);
    EXPECT_EQ(serial.device, "/dev/ttyS0");
    EXPECT_EQ(serial.baud, 38400);
    EXPECT_EQ(parseRobotAddress("serial:///dev/ttyUSB1").baud, 9600);
    EXPECT_EQ(parseRobotAddress("rawlog:run.rawlog").file, "run.rawlog");
}

TEST(RobotAddress, BadOnesSayWhatIsWrongAndWhatIsAccepted)
{
    for (const char* text : {"", "simulator", "sim:", "tcp://", "tcp://host:port",
                             "tcp://host:70000", "serial://ttyS0", "serial:///dev/ttyS0?speed=9600",
                             "serial:///dev/ttyS0?baud=fast", "rawlog:"})
    {
        try
        {
            parseRobotAddress(text);
            ADD_FAILURE() << "accepted '" << text << "'";
        }
        catch (const std::invalid_argument& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find(std::string("'") + text + "'"), std::string::npos) << m;
            EXPECT_NE(m.find("tcp://HOST:PORT"), std::string::npos) << m;
        }
    }
}

TEST(RobotAddress, OpensSimulatorsAndReplays)
{
    OpenOptions o;
    o.map = MARCO_MAPS_DIR "/office/office.map";
    auto sim = openRobot(parseRobotAddress("sim"), o).robot;

    EXPECT_EQ(sim->update(0.5).connection, marco::robot::ConnectionState::Connected);
    EXPECT_THROW(openRobot(parseRobotAddress("sim:/no/such.map"), o), marco::core::InputError);
    auto replay =
        openRobot(parseRobotAddress("rawlog:" MARCO_MRPT_DATASETS_DIR "/localization_demo.rawlog"),
                  o)
            .robot;
    EXPECT_EQ(replay->info().type, "rawlog");
    auto tcp = openRobot(parseRobotAddress("tcp://127.0.0.1:28199"), o).robot;
    EXPECT_NE(tcp->state().connection, marco::robot::ConnectionState::Connected)
        << "not until update()";
}
