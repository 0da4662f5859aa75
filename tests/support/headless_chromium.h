// Test helper: a page as headless Chromium draws it from a file:// URL, and the attributes of
// the #rcvsim-status element the page writes once drawn (errors, canvases, nonblank...).
#pragma once

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

namespace rcvsim::test {

namespace fs = std::filesystem;

/// Where Debian's chromium is.
inline const std::string kChromium = "/usr/bin/chromium";

inline std::string fileUrl(const fs::path& path) {
  std::string url = "file://";
  for (const char c : fs::absolute(path).string()) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) ||
                       std::string("/-._~").find(c) != std::string::npos;
    char escaped[4];
    std::snprintf(escaped, sizeof escaped, "%%%02X", static_cast<unsigned char>(c));
    url += plain ? std::string(1, c) : std::string(escaped);
  }
  return url;
}

// chromium's stdout for the page (with `fragment`, "#...", after its address), with a fresh
// profile so that runs share no storage
inline std::string chromium(const fs::path& dir, const std::string& action, const fs::path& page,
                            const std::string& fragment = "") {
  const fs::path profile = dir / "profile";
  fs::remove_all(profile);
  const std::string command =
      "timeout 60 " + kChromium +
      " --headless --no-sandbox --disable-gpu --hide-scrollbars"
      " --window-size=1280,2400 --virtual-time-budget=5000 --user-data-dir='" +
      profile.string() + "' " + action + " '" + fileUrl(page) + fragment + "' 2>'" +
      (dir / "chromium.log").string() + "'";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[65536];
  size_t n = 0;
  while (pipe && (n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  if (pipe) pclose(pipe);
  return out;
}

// the attributes of #rcvsim-status in the dumped DOM: errors, canvases, nonblank, map-rect...
inline std::map<std::string, std::string> pageStatus(const std::string& dom) {
  std::map<std::string, std::string> status;
  // searched from the element on: a regex over the whole inlined library is slow
  const size_t at = dom.find("<div id=\"rcvsim-status\"");
  if (at == std::string::npos) return status;
  const std::string element = dom.substr(at, 4096);
  std::smatch tag;
  if (!std::regex_search(element, tag, std::regex("^<div[^>]*>([^<]*)"))) return status;
  status["text"] = tag[1];
  const std::string attributes = tag[0];
  const std::regex attribute("data-([a-z-]+)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(attributes.begin(), attributes.end(), attribute);
       it != std::sregex_iterator(); ++it)
    status[(*it)[1]] = (*it)[2];
  return status;
}

}  // namespace rcvsim::test
