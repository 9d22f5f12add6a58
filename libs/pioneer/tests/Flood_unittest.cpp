// SPDX-License-Identifier: BSD-3-Clause
// A client that floods marco-sim's server with garbage: the server reads a bounded amount per
// poll (the simulation and its timers keep running), ends the flooder's session as a counted
// flood, and serves the next client normally. Over loopback, in stepped simulated time; the
// flooder writes from its own thread as fast as it can. Timeouts only bound a failure.
#include <gtest/gtest.h>
#include <marco/pioneer/Client.h>
#include <marco/pioneer/TcpServer.h>
#include <marco/sim/Simulator.h>

#include <arpa/inet.h>
#include <atomic>
#include <netinet/in.h>
#include <random>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

using namespace marco;
using namespace marco::pioneer;
using mrpt::math::TPose2D;

namespace
{
map::World room()
{
    map::World w;
    w.outline = map::rectangleObject("room", map::ObjectCode::Outline, 0, 0, 8, 6);
    return w;
}

int connectTo(unsigned short port)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (fd < 0 || ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    {
        if (fd >= 0)
        {
            ::close(fd);
        }
        return -1;
    }
    return fd;
}

/** Random bytes (seeded) as fast as the socket takes them, until the server drops the
 *  connection or the test ends. */
class Flooder
{
public:
    explicit Flooder(unsigned short port) : m_fd(connectTo(port))
    {
        timeval t{0, 20000};  // a blocked send wakes up to look at the stop flag
        ::setsockopt(m_fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
        m_thread = std::thread([this] {
            std::mt19937 rng(7);
            std::vector<std::uint8_t> chunk(4096);
            while (!m_stop)
            {
                for (auto& b : chunk)
                {
                    b = static_cast<std::uint8_t>(rng());
                }
                const ssize_t n = ::send(m_fd, chunk.data(), chunk.size(), MSG_NOSIGNAL);
                if (n > 0)
                {
                    m_sent += static_cast<std::size_t>(n);
                }
                else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
                {
                    m_dropped = true;  // the server closed it
                    return;
                }
            }
        });
    }
    ~Flooder()
    {
        m_stop = true;
        m_thread.join();
        ::close(m_fd);
    }
    bool connected() const { return m_fd >= 0; }
    bool dropped() const { return m_dropped; }
    std::size_t sent() const { return m_sent; }

private:
    int m_fd;
    std::atomic<bool> m_stop{false}, m_dropped{false};
    std::atomic<std::size_t> m_sent{0};
    std::thread m_thread;
};
}  // namespace

TEST(Flood, ServerReadsABoundedAmountPerPoll)
{
    sim::Simulator sim(room(), {}, TPose2D(2, 3, 0));
    TcpServer server(sim, 28116);
    const int fd = connectTo(28116);
    ASSERT_GE(fd, 0);
    server.poll(0.2, 0);  // accepted
    ASSERT_TRUE(server.session());
    std::vector<std::uint8_t> junk(64 * 1024);
    std::mt19937 rng(3);
    for (auto& b : junk)
    {
        b = static_cast<std::uint8_t>(rng() % 250);  // (no 0xFA: not one header in it)
    }
    const ssize_t sent = ::send(fd, junk.data(), junk.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    ASSERT_GT(sent, 3 * 4096) << "loopback takes a few KiB at once";
    server.poll(0.2, 0.01);
    const std::uint64_t first = server.session()->parseStats().garbage;
    EXPECT_GT(first, 0u);
    EXPECT_LE(first, 4096u) << "at most max_read_per_poll bytes per poll";
    server.poll(0.2, 0.02);
    EXPECT_LE(server.session()->parseStats().garbage, 2 * 4096u);
    EXPECT_GT(server.session()->parseStats().garbage, first) << "and the rest at the next polls";
    ::close(fd);
}

TEST(Flood, AFloodIsDroppedAndTheNextClientIsServedAtTheNormalRate)
{
    sim::Simulator sim(room(), {}, TPose2D(2, 3, 0));
    TcpServer server(sim, 28117);
    std::vector<std::string> log;
    server.setLog([&](const std::string& line) { log.push_back(line); });
    Flooder flood(28117);
    ASSERT_TRUE(flood.connected());
    server.poll(0.2, 0);  // the flooder is the first client
    ASSERT_TRUE(server.clientConnected());

    // the next client connects while the flood goes on; its clock is the simulated time
    ClientParams cp;
    cp.retry_period = 0.2;
    Client client(std::make_unique<TcpStream>("127.0.0.1", 28117), cp, [&] { return sim.state().time; });
    int steps = 0;
    const auto step = [&] {
        server.poll(0.002, sim.state().time);
        sim.update(0.01);
        server.tick(sim.state().time);
        client.update(0.002);
        ++steps;
    };
    for (int k = 0; k < 3000 && client.state().connection != robot::ConnectionState::Connected; ++k)
    {
        step();
    }
    ASSERT_EQ(client.state().connection, robot::ConnectionState::Connected)
        << "after " << sim.state().time << " s simulated, " << flood.sent() << " bytes flooded";
    EXPECT_NEAR(sim.state().time, 0.01 * steps, 1e-6) << "the simulation ran all along";
    EXPECT_EQ(server.clientsFlooding(), 1u);
    EXPECT_EQ(server.clientsServed(), 2u);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_NE(log[0].find("client dropped"), std::string::npos) << log[0];
    for (int k = 0; k < 500 && !flood.dropped(); ++k)
    {
        step();  // (the flooder's thread notices at its next send)
    }
    EXPECT_TRUE(flood.dropped()) << "the server closed the flooder's connection";

    // SIPs at the normal rate: 10 per simulated second
    const auto before = client.sipsReceived();
    for (int k = 0; k < 200; ++k)
    {
        step();
    }
    EXPECT_NEAR(static_cast<double>(client.sipsReceived() - before), 20.0, 1.0);
    EXPECT_EQ(client.parseStats().errors(), 0u);
    client.setVelocity(0.2);
    for (int k = 0; k < 150; ++k)
    {
        step();
    }
    EXPECT_GT(sim.state().velocity, 0.15) << "and it drives";
}
