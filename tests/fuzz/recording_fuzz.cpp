// libFuzzer target for recordings (parseRecording): any bytes give a recording or an error, never
// a crash, a hang or a leak. Each input is parsed as it is (the checksum turns away nearly every
// mutation) and once more re-signed: its end line's checksum recomputed the way the writer does,
// so that the mutations reach the header, the embedded files and the frames behind it. Its seed
// corpus (corpus/recording) is written by `rcvsim --record`; refresh it when the format changes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rcvsim/core/hash.h"
#include "rcvsim/sim/recording.h"

namespace {

void parse(const std::string& text) {
  const rcvsim::Result<rcvsim::Recording> recording = rcvsim::parseRecording(text, "fuzz.rec");
  volatile size_t sink =
      recording.ok() ? recording->changes.size() : recording.describeErrors().size();
  (void)sink;
}

// the text with its last end line's checksum replaced by the body's true one
std::string resigned(const std::string& text) {
  const size_t end = text.rfind("\nend ");
  if (end == std::string::npos) return {};
  const std::string body = text.substr(0, end + 1);
  const size_t hash_at = end + 5;
  const size_t hash_end = text.find_first_of(" \n", hash_at);
  const std::string hash =
      text.substr(hash_at, hash_end == std::string::npos ? std::string::npos : hash_end - hash_at);
  rcvsim::StateHasher hasher;
  hasher.addBytes(body.data(), body.size());
  return body + "end " + hash + " " + rcvsim::hashToHex(hasher.value()) + "\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  parse(text);
  if (const std::string signed_text = resigned(text); !signed_text.empty()) parse(signed_text);
  return 0;
}
