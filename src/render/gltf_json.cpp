#include "gltf_json.h"

#include <cctype>
#include <iterator>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "rcvsim/core/quote.h"

namespace rcvsim::gltf {

namespace {

using Json = nlohmann::json;

// glTF needs a handful of levels; anything far deeper is an attack on a recursive parser
constexpr size_t kMaxJsonDepth = 64;
constexpr size_t kMaxJsonValues = 1'000'000;

// A character iterator over the text that notes how far nlohmann's lexer has read, so that an
// event of a SAX parse can tell where in the text it is.
class ReadingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  ReadingIterator(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  ReadingIterator& operator++() {
    *furthest_ = ++at_;
    return *this;
  }
  ReadingIterator operator++(int) {
    ReadingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const ReadingIterator& other) const { return at_ == other.at_; }

 private:
  const char* at_;
  const char** furthest_;
};

// Where a SAX parse is in its text. Between two events there are only separators (white space,
// commas, colons) and the token of the later event, so an event's token starts at the first
// character past the separators after the last event.
class TextPosition {
 public:
  explicit TextPosition(std::string_view text) : text_(text), read_(text.data()) {}
  ReadingIterator begin() { return {text_.data(), &read_}; }
  ReadingIterator end() { return {text_.data() + text_.size(), &read_}; }
  // the offset of the current event's token; to be called once by every event
  size_t next() {
    size_t at = last_;
    while (at < text_.size() && (std::isspace(static_cast<unsigned char>(text_[at])) ||
                                 text_[at] == ',' || text_[at] == ':'))
      ++at;
    last_ = size_t(read_ - text_.data());
    return at;
  }

 private:
  std::string_view text_;
  const char* read_;
  size_t last_ = 0;
};

// 1-based line and column (in bytes) of an offset in the text
std::pair<int, int> lineAndColumn(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, int(offset - line_start) + 1};
}

// nlohmann's message without its own "[json.exception...] parse error at line 1, column 5: "
// (the error carries the position) and with the token it quotes shortened
std::string lexerMessage(const std::string& what) {
  std::string message = what;
  if (const size_t position = message.find(": ");
      message.starts_with("[json.exception.") && position != std::string::npos)
    message.erase(0, position + 2);
  constexpr std::string_view kLastRead = "; last read: '";
  const size_t token = message.find(kLastRead);
  if (token == std::string::npos) return shortened(message, 3 * kQuotedBytes);
  const size_t start = token + kLastRead.size();
  size_t stop = message.rfind("'; expected ");
  if (stop == std::string::npos || stop < start) stop = message.rfind('\'');
  if (stop == std::string::npos || stop < start) return shortened(message, 3 * kQuotedBytes);
  return message.substr(0, start) +
         shortened(std::string_view(message).substr(start, stop - start)) + message.substr(stop);
}

// A SAX handler to which every scalar is one event, value(): the handlers here look at where a
// value is, never at what it is.
class ScalarsAsValues : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }

 protected:
  virtual bool value() = 0;
};

// The shape of the JSON before it is built: nesting, size, and duplicate keys (which parsers
// resolve differently, so assimp could read another value than the checks looked at).
class JsonShapeCheck : public ScalarsAsValues {
 public:
  explicit JsonShapeCheck(TextPosition& position) : position_(position) {}
  std::string problem;
  size_t at = 0;  ///< offset of the problem in the text

  bool start_object(size_t) override {
    keys_.emplace_back();
    return open();
  }
  bool key(string_t& key) override {
    at = position_.next();
    if (keys_.back().insert(key).second) return true;
    problem = "the key " + quote(key) + " appears twice in one object";
    return false;
  }
  bool end_object() override {
    position_.next();
    keys_.pop_back();
    --depth_;
    return true;
  }
  bool start_array(size_t) override { return open(); }
  bool end_array() override {
    position_.next();
    --depth_;
    return true;
  }
  bool parse_error(size_t byte, const std::string&, const nlohmann::detail::exception& e) override {
    problem = "not valid JSON: " + lexerMessage(e.what());
    at = byte > 0 ? byte - 1 : 0;  // nlohmann counts the bytes read, the last one the bad one
    return false;
  }

 private:
  bool value() override {
    at = position_.next();
    if (++values_ <= kMaxJsonValues) return true;
    problem = "the JSON holds more than " + std::to_string(kMaxJsonValues) + " values";
    return false;
  }
  bool open() {
    if (++depth_ <= kMaxJsonDepth) return value();
    at = position_.next();
    problem = "the JSON is nested more than " + std::to_string(kMaxJsonDepth) + " levels deep";
    return false;
  }

  TextPosition& position_;
  std::vector<std::set<std::string>> keys_;
  size_t depth_ = 0, values_ = 0;
};

// Finds where an element named by its path starts: the offset of the longest part of the path
// that is in the text, at the key of a member or the value of an array element.
class FieldLocator : public ScalarsAsValues {
 public:
  FieldLocator(TextPosition& position, std::string field)
      : position_(position), field_(std::move(field)) {}
  std::optional<size_t> at;  ///< where the longest part found starts

  bool start_object(size_t) override { return open(true); }
  bool start_array(size_t) override { return open(false); }
  bool key(string_t& key) override {
    frames_.back().key = key;
    return note(memberPath(frames_.back()), position_.next());
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  struct Frame {
    std::string path;  // of the object or array itself
    bool object = false;
    std::string key;  // the member being read
    size_t next_index = 0;
  };

  static std::string memberPath(const Frame& f) {
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }
  // the path of the value the parse is at
  std::string valuePath() {
    if (frames_.empty()) return "";
    Frame& f = frames_.back();
    return f.object ? memberPath(f) : f.path + "[" + std::to_string(f.next_index++) + "]";
  }
  bool value() override {
    const size_t offset = position_.next();
    return note(valuePath(), offset);
  }
  bool open(bool object) {
    const size_t offset = position_.next();
    std::string path = valuePath();
    const bool more = note(path, offset);
    frames_.push_back({std::move(path), object, "", 0});
    return more;
  }
  bool close() {
    position_.next();
    frames_.pop_back();
    return true;
  }
  // keeps the offset of a longer part of the field; false (stop) once the whole field is found
  bool note(const std::string& path, size_t offset) {
    const bool part =
        path.empty() || path == field_ ||
        (field_.starts_with(path) && (field_[path.size()] == '.' || field_[path.size()] == '['));
    if (part && (!at || path.size() > found_length_)) {
      at = offset;
      found_length_ = path.size();
    }
    return path != field_;
  }

  TextPosition& position_;
  std::string field_;
  std::vector<Frame> frames_;
  size_t found_length_ = 0;
};

}  // namespace

Result<Json> parseJson(std::string_view text, const std::string& path) {
  TextPosition position(text);
  JsonShapeCheck shape(position);
  if (!Json::sax_parse(position.begin(), position.end(), &shape)) {
    const auto [line, column] = lineAndColumn(text, shape.at);
    return Error{path, line, column, "", shape.problem};
  }
  Json root = Json::parse(text.begin(), text.end(), nullptr, false);
  if (root.is_discarded()) return Error{path, 0, 0, "", "not valid JSON"};
  if (!root.is_object()) return Error{path, 1, 1, "", "a glTF file's JSON must be an object"};
  return root;
}

void locateField(std::string_view text, Error& error) {
  if (error.field.empty()) return;
  TextPosition position(text);
  FieldLocator locator(position, error.field);
  Json::sax_parse(position.begin(), position.end(), &locator);
  if (!locator.at) return;
  std::tie(error.line, error.column) = lineAndColumn(text, *locator.at);
}

// a JSON value for a message: scalars as written (shortened), containers by kind
std::string shown(const Json& value) {
  if (value.is_string()) return quote(value.get_ref<const std::string&>());
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return shortened(value.dump());
}

std::string plural(size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

namespace {

uint32_t littleEndian32(std::string_view bytes, size_t offset) {
  uint32_t value = 0;
  for (size_t i = 4; i-- > 0;) value = value << 8 | uint8_t(bytes[offset + i]);
  return value;
}

}  // namespace

Result<GlbChunks> splitGlb(std::string_view bytes, const std::string& path) {
  constexpr uint32_t kMagic = 0x46546C67, kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;
  constexpr size_t kHeader = 12, kChunkHeader = 8;
  auto fail = [&](const std::string& what) {
    return Error{path, 0, 0, "", "not a valid .glb: " + what};
  };
  if (bytes.size() < kHeader + kChunkHeader) return fail("shorter than its header");
  if (littleEndian32(bytes, 0) != kMagic) return fail("it does not start with \"glTF\"");
  if (const uint32_t version = littleEndian32(bytes, 4); version != 2)
    return fail("version " + std::to_string(version) + " (only 2 is supported)");
  if (littleEndian32(bytes, 8) != bytes.size())
    return fail("its header gives a length of " + std::to_string(littleEndian32(bytes, 8)) +
                " bytes, the file has " + std::to_string(bytes.size()));
  const size_t json_length = littleEndian32(bytes, kHeader);
  if (littleEndian32(bytes, kHeader + 4) != kJsonChunk) return fail("the first chunk is not JSON");
  if (json_length == 0 || json_length % 4 || json_length > bytes.size() - kHeader - kChunkHeader)
    return fail("the JSON chunk's length (" + std::to_string(json_length) +
                ") is not a multiple of 4 inside the file");
  GlbChunks chunks{bytes.substr(kHeader + kChunkHeader, json_length), std::nullopt};
  const size_t bin = kHeader + kChunkHeader + json_length;
  if (bin == bytes.size()) return chunks;
  if (bytes.size() - bin < kChunkHeader || littleEndian32(bytes, bin + 4) != kBinChunk)
    return fail("the second chunk is not BIN");
  const size_t bin_length = littleEndian32(bytes, bin);
  if (bin_length % 4 || bin_length != bytes.size() - bin - kChunkHeader)
    return fail("the BIN chunk's length (" + std::to_string(bin_length) +
                ") is not a multiple of 4 that ends the file");
  chunks.bin_length = bin_length;
  return chunks;
}

// bytes per component of a glTF componentType, 0 for none
uint64_t componentBytes(uint64_t component_type) {
  switch (component_type) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      return 0;
  }
}

uint64_t componentsOfType(const std::string& type) {
  static const std::map<std::string, uint64_t> kComponents = {
      {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};
  const auto it = kComponents.find(type);
  return it == kComponents.end() ? 0 : it->second;
}

const char* primitiveModeName(uint64_t mode) {
  static const char* const kNames[] = {"points",    "lines",          "line loop",   "line strip",
                                       "triangles", "triangle strip", "triangle fan"};
  return mode < std::size(kNames) ? kNames[mode] : "not a glTF mode";
}

// The decoded size of base64 text, or nothing when it is not base64.
std::optional<uint64_t> base64Bytes(std::string_view text) {
  if (text.size() % 4) return std::nullopt;
  size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
  const auto is_digit = [](char c) { return std::isalnum(uint8_t(c)) || c == '+' || c == '/'; };
  if (!std::all_of(text.begin(), text.end() - ptrdiff_t(padding), is_digit)) return std::nullopt;
  return text.size() / 4 * 3 - padding;
}

}  // namespace rcvsim::gltf
