#include "http_listen.h"

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>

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

std::thread serveInBackground(httplib::Server& server) {
  std::thread serving([&server] { server.listen_after_bind(); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!server.is_running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return serving;
}

void stopServing(httplib::Server& server, std::thread& serving) {
  server.stop();
  if (serving.joinable()) serving.join();
}

}  // namespace rcvsim
