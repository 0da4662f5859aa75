// Test helper: clients of an instructor's station, as a browser or a script talks to it, and one
// that asks for the live stream and never reads. Include it after the project's headers: the
// OpenSSL headers httplib.h pulls in define names Eigen uses.
#pragma once

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include "headless_chromium.h"

namespace rcvsim::test {

/// A client of the station on this machine's `port`. A client of fifty at once may wait for
/// its answer as a browser does, so it waits up to 15 s.
inline httplib::Client stationClient(int port) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(15, 0);
  return client;
}

/// A raw connection to the station on `port` that asks for the live stream and never reads
/// what comes, with a small receive buffer that fills at once; -1 when it cannot connect.
inline int openSilentStream(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int small = 4096;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) return -1;
  const std::string request = "GET /api/stream HTTP/1.1\r\nHost: x\r\n\r\n";
  if (write(fd, request.data(), request.size()) != ssize_t(request.size())) return -1;
  return fd;
}

/// What headless Chromium's DOM of `url` is once its virtual clock has run `budget_ms`, with a
/// fresh profile in `profile`.
inline std::string chromiumDom(const std::string& url, const std::string& profile,
                               int budget_ms = 3000, const std::string& size = "1600,1000") {
  const std::string command = "timeout 90 " + kChromium +
                              " --headless --no-sandbox --disable-gpu"
                              " --hide-scrollbars --window-size=" +
                              size + " --virtual-time-budget=" + std::to_string(budget_ms) +
                              " --user-data-dir='" + profile + "' --dump-dom '" + url +
                              "' 2>/dev/null";
  std::string dom;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[65536];
  for (size_t n; pipe && (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) dom.append(buffer, n);
  if (pipe) pclose(pipe);
  return dom;
}

}  // namespace rcvsim::test
