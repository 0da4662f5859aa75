// Internal to src/station: how the station and the lobby take their port.
#pragma once

#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace rcvsim {

/// Binds `server` to `host`:`port` (0: any free port) and returns the port, or -1. Only
/// SO_REUSEADDR: the library's SO_REUSEPORT would let a second server bind the same port and
/// share its clients. Debian's library listens with a backlog of 5, so a burst of new
/// connections (a classroom opening its pages) lost requests; the socket listens again, deeper.
int bindServer(httplib::Server& server, const std::string& host, int port);
/// Serves a bound `server` on a thread of its own, returned once it is serving: a server stopped
/// before its loop began would start the loop after and never end (a run that ended at once
/// hung in its station's destructor).
std::thread serveInBackground(httplib::Server& server);
/// Stops `server` and waits for its thread `serving` to end.
void stopServing(httplib::Server& server, std::thread& serving);

}  // namespace rcvsim
