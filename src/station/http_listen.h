// Internal to src/station: how the station and the lobby take their port.
#pragma once

#include <string>

namespace httplib {
class Server;
}

namespace rcvsim {

/// Binds `server` to `host`:`port` (0: any free port) and returns the port, or -1. Only
/// SO_REUSEADDR: the library's SO_REUSEPORT would let a second server bind the same port and
/// share its clients. Debian's library listens with a backlog of 5, so a burst of new
/// connections (a classroom opening its pages) lost requests; the socket listens again, deeper.
int bindServer(httplib::Server& server, const std::string& host, int port);

}  // namespace rcvsim
