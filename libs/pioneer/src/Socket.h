// SPDX-License-Identifier: BSD-3-Clause
// A listening TCP socket and its connections, on POSIX sockets. Written here because MRPT's
// CServerTCPSocket does not set SO_REUSEADDR: after a server with a client goes away, its port
// cannot be bound again for about a minute (TIME_WAIT), so marco-sim could not be restarted
// at once, nor a test reuse its port. Private to the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace marco::pioneer::detail
{
class TcpConnection
{
public:
    explicit TcpConnection(int fd);
    ~TcpConnection();
    TcpConnection(const TcpConnection&) = delete;
    TcpConnection& operator=(const TcpConnection&) = delete;
    bool isOpen() const { return m_fd >= 0; }
    /** Up to max bytes, waiting at most timeout_ms for the first; 0 when none came. The
     *  connection closes when the peer has gone. */
    std::size_t read(std::uint8_t* buffer, std::size_t max, int timeout_ms);
    /** What the socket takes of the bytes now, without waiting (0 when its buffer is full);
     *  nothing, and closed, when the peer has gone. */
    std::size_t writeSome(const std::uint8_t* bytes, std::size_t count);
    void close();

private:
    int m_fd;
};

class TcpListener
{
public:
    /** Throws std::runtime_error naming the address when it cannot listen. */
    TcpListener(const std::string& address, unsigned short port);
    ~TcpListener();
    TcpListener(const TcpListener&) = delete;
    TcpListener& operator=(const TcpListener&) = delete;
    /** A new connection, waiting at most timeout_ms; nullptr when none. */
    std::unique_ptr<TcpConnection> accept(int timeout_ms);

private:
    int m_fd{-1};
};

}  // namespace marco::pioneer::detail
