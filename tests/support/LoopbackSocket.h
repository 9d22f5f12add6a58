// SPDX-License-Identifier: BSD-3-Clause
// A raw TCP client on loopback for the tests that play a misbehaving robot client (one that
// floods, or stops reading): the protocol's own client behaves too well for that.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace marco::testsupport
{
/** A socket connected to 127.0.0.1:port, or -1. receive_buffer > 0 sets SO_RCVBUF (bytes)
 *  before connecting, so that a client that does not read fills it soon. */
inline int connectToLoopback(unsigned short port, int receive_buffer = 0)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
    {
        return -1;
    }
    if (receive_buffer > 0)
    {
        ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    }
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    {
        ::close(fd);
        return -1;
    }
    return fd;
}

}  // namespace marco::testsupport
