#include "rcvsim/records/records.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>

#include "outbox_store.h"
#include "rcvsim/core/hash.h"

namespace rcvsim {

namespace records {

std::string textOf(const SqlValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* n = std::get_if<int64_t>(&value)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&value)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", *d);  // every bit of a double, as text
    return text;
  }
  return "";
}

double numberOf(const SqlValue& value) {
  if (const auto* n = std::get_if<int64_t>(&value)) return double(*n);
  if (const auto* d = std::get_if<double>(&value)) return *d;
  return 0.0;
}

}  // namespace records

namespace {

bool isServerUrl(const std::string& where) {
  return where.rfind("postgresql://", 0) == 0 || where.rfind("postgres://", 0) == 0;
}

}  // namespace

Result<std::unique_ptr<RecordStore>> openRecords(const std::string& where,
                                                 const std::string& outbox_folder) {
  if (isServerUrl(where)) {
    std::error_code ec;
    std::filesystem::create_directories(outbox_folder, ec);
    // one outbox per server, so a station that changes servers sends each its own
    StateHasher url;
    url.addBytes(where.data(), where.size());
    const std::string outbox = outbox_folder + "/outbox-" + hashToHex(url.value()) + ".db";
    Result<std::unique_ptr<records::OutboxStore>> store = records::OutboxStore::open(where, outbox);
    if (!store) return store.errors();
    return std::unique_ptr<RecordStore>(std::move(store).value());
  }
  const std::filesystem::path parent = std::filesystem::path(where).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  Result<std::unique_ptr<records::SqlConnection>> db = records::openSqlite(where);
  if (!db) return db.errors();
  Result<std::unique_ptr<records::SqlRecordStore>> store =
      records::SqlRecordStore::open(std::move(db).value());
  if (!store) return store.errors();
  return std::unique_ptr<RecordStore>(std::move(store).value());
}

int recordsSchemaVersion() {
  return records::currentSchemaVersion();
}

std::string traineeNameProblem(const std::string& name) {
  constexpr size_t kMaxNameBytes = 64;
  if (name.empty()) return "a trainee's name is not empty";
  if (name.size() > kMaxNameBytes)
    return "a trainee's name is at most " + std::to_string(kMaxNameBytes) + " bytes";
  if (name.front() == ' ' || name.back() == ' ')
    return "a trainee's name has no spaces at its ends";
  for (const unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return "a trainee's name has no control characters";
  return "";
}

std::string newUuid() {
  // from the kernel's random source each time: a generator seeded once would give a forked
  // process (a station's workers) the same ids as its parent
  std::random_device random;
  const auto next64 = [&] { return uint64_t(random()) << 32 | uint64_t(random()); };
  uint64_t hi = next64(), lo = next64();
  hi = (hi & ~0xF000ull) | 0x4000ull;                  // version 4
  lo = (lo & ~(0xC000ull << 48)) | (0x8000ull << 48);  // the RFC 4122 variant
  char text[40];
  std::snprintf(text, sizeof text, "%08x-%04x-%04x-%04x-%012llx", unsigned(hi >> 32),
                unsigned((hi >> 16) & 0xFFFF), unsigned(hi & 0xFFFF), unsigned(lo >> 48),
                static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFull));
  return text;
}

std::string stationName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 && name[0] ? name : "station";
}

std::string utcNow() {
  // to the millisecond: attempts are listed in the order they started, and two can start in
  // one second (a scripted class, stations side by side)
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[40];
  const size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + n, sizeof text - n, ".%03dZ", int(ms.count()));
  return text;
}

}  // namespace rcvsim
