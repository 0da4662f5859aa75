#include "http_listen.h"

#include <httplib.h>
#include <sys/socket.h>

namespace rcvsim {

namespace {

// connections the kernel holds for the server before it accepts them
constexpr int kListenBacklog = 128;

}  // namespace

int bindServer(httplib::Server& server, const std::string& host, int port) {
  int listening = -1;
  server.set_socket_options([&listening](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    listening = sock;
  });
  const int bound = port == 0                         ? server.bind_to_any_port(host)
                    : server.bind_to_port(host, port) ? port
                                                      : -1;
  if (bound > 0 && listening >= 0) ::listen(listening, kListenBacklog);
  return bound > 0 ? bound : -1;
}

}  // namespace rcvsim
