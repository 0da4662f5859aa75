#include "structure_check.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <tuple>

namespace rcvsim::structure {
namespace {

namespace fs = std::filesystem;

// every project header is included as "rcvsim/<module>/<name>.h"
constexpr std::string_view kProjectPrefix = "rcvsim/";

// ---- the rules as data -------------------------------------------------------------------------

// one row of the module table: the modules whose headers and targets a module may use
struct ModuleRule {
  std::string_view module;
  std::vector<std::string_view> modules;
  // single headers of other modules it may include, and link a target built from their .cpp alone
  std::vector<std::string_view> headers = {};
  bool unrestricted = false;
};

const std::vector<ModuleRule>& moduleRules() {
  static const std::vector<ModuleRule> rules = {
      {"core", {"core"}},
      {"physics", {"core", "physics"}},
      {"world", {"core", "world"}},
      {"vehicle", {"core", "physics", "vehicle"}},
      {"scenario", {"core", "world", "vehicle", "scenario"}},
      {"sim", {"core", "physics", "world", "vehicle", "scenario", "sim"}},
      {"input", {"core", "input"}},
      {"hud", {"core", "hud"}},
      {"audio", {"core", "audio"}},
      {"render", {"core", "world", "hud", "render"}, {"rcvsim/vehicle/vehicle_settings.h"}},
      {"records", {"core", "records"}},
      {"station", {"core", "station"}},
      {"editor", {"core", "world", "vehicle", "scenario", "editor"}},
      {"app", {}, {}, true},
  };
  return rules;
}

const ModuleRule* findModuleRule(std::string_view module) {
  for (const ModuleRule& rule : moduleRules()) {
    if (rule.module == module) return &rule;
  }
  return nullptr;
}

bool contains(const std::vector<std::string_view>& list, std::string_view item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

bool allowsModule(const ModuleRule& rule, std::string_view module) {
  return rule.unrestricted || contains(rule.modules, module);
}

std::string join(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::string_view item : items) out += (out.empty() ? "" : ", ") + std::string(item);
  return out;
}

// "core, world, hud, render, vehicle/vehicle_settings.h"
std::string allowedIncludes(const ModuleRule& rule) {
  std::vector<std::string_view> allowed = rule.modules;
  for (std::string_view header : rule.headers) {
    allowed.push_back(header.substr(kProjectPrefix.size()));
  }
  return join(allowed);
}

// "core, world, hud, render, a target of vehicle/vehicle_settings.cpp alone"
std::string allowedLinks(const ModuleRule& rule) {
  std::string allowed = join(rule.modules);
  for (std::string_view header : rule.headers) {
    const fs::path source =
        fs::path(header.substr(kProjectPrefix.size())).replace_extension(".cpp");
    allowed += ", a target of " + source.generic_string() + " alone";
  }
  return allowed;
}

// a third-party library, the modules that may use it and how to recognise it
struct LibraryRule {
  std::string_view library;
  std::vector<std::string_view> modules;
  std::vector<std::string_view> header_prefixes;
  // prefixes too short to tell from a local header, so only matched in <...> includes
  std::vector<std::string_view> angled_header_prefixes;
  std::vector<std::string_view> link_targets;
  // modules whose public headers may name the library's types: input's API takes SDL events
  std::vector<std::string_view> public_modules = {};
};

const std::vector<LibraryRule>& libraryRules() {
  static const std::vector<LibraryRule> rules = {
      {"Bullet",
       {"physics", "vehicle"},
       {"BulletCollision/", "BulletDynamics/", "BulletSoftBody/", "LinearMath/", "bullet/"},
       {"bt"},
       {"PkgConfig::BULLET"}},
      {"GL/EGL",
       {"render"},
       {"GL/", "GLES2/", "GLES3/", "EGL/", "KHR/", "epoxy/", "glad/"},
       {},
       {"PkgConfig::EGL", "PkgConfig::OPENGL"}},
      {"SDL",
       {"render", "input", "app"},
       {"SDL.h", "SDL_", "SDL2/"},
       {},
       {"PkgConfig::SDL2"},
       {"input"}},
      {"OpenAL", {"audio"}, {"AL/"}, {}, {"PkgConfig::OPENAL"}},
      // the records' databases stay behind their store
      {"SQLite", {"records"}, {"sqlite3.h"}, {}, {"PkgConfig::SQLITE3"}},
      {"libpq", {"records"}, {"libpq-fe.h", "postgresql/"}, {}, {"PkgConfig::LIBPQ"}},
      {"assimp", {"render"}, {"assimp/"}, {}, {"PkgConfig::ASSIMP"}},
      // the station's HTTP server stays behind StationServer
      {"cpp-httplib", {"station"}, {"httplib.h"}, {}, {"PkgConfig::HTTPLIB"}},
      // the hud fills ImGui's draw lists; render owns its GL back end; app feeds it input
      {"Dear ImGui",
       {"hud", "render", "app"},
       {"imgui.h", "imgui_", "backends/imgui_impl", "imgui/"},
       {},
       {"PkgConfig::IMGUI"}},
  };
  return rules;
}

bool startsWithAny(std::string_view text, const std::vector<std::string_view>& prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](std::string_view prefix) { return text.starts_with(prefix); });
}

const LibraryRule* libraryOfHeader(std::string_view header, bool angled) {
  for (const LibraryRule& rule : libraryRules()) {
    if (startsWithAny(header, rule.header_prefixes) ||
        (angled && startsWithAny(header, rule.angled_header_prefixes))) {
      return &rule;
    }
  }
  return nullptr;
}

const LibraryRule* libraryOfLinkTarget(std::string_view target) {
  for (const LibraryRule& rule : libraryRules()) {
    if (contains(rule.link_targets, target)) return &rule;
  }
  return nullptr;
}

// ---- reading the tree --------------------------------------------------------------------------

struct SourceFile {
  std::string path;  // relative to the root, '/' separated
  std::string text;
};

bool isHeader(const fs::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".h" || extension == ".hpp" || extension == ".hh";
}

bool isSource(const fs::path& path) {
  const std::string extension = path.extension().string();
  return isHeader(path) || extension == ".cpp" || extension == ".cc" || extension == ".cxx" ||
         extension == ".inl";
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// files under <root>/<folder> that pass the filter, sorted so reports are stable
std::vector<SourceFile> readFiles(const fs::path& root, const std::vector<std::string>& folders,
                                  const std::function<bool(const fs::path&)>& filter) {
  std::vector<SourceFile> files;
  for (const std::string& folder : folders) {
    std::error_code error;
    for (fs::recursive_directory_iterator it(root / folder, error), end; !error && it != end;
         it.increment(error)) {
      if (!it->is_regular_file() || !filter(it->path())) continue;
      files.push_back({it->path().lexically_relative(root).generic_string(), readFile(it->path())});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const SourceFile& a, const SourceFile& b) { return a.path < b.path; });
  return files;
}

// "src/<m>/..." and "include/rcvsim/<m>/..." belong to module m, other paths to none ("")
std::string moduleOf(std::string_view relative_path) {
  std::vector<std::string> parts;
  for (const fs::path& part : fs::path(relative_path)) parts.push_back(part.string());
  if (parts.size() >= 3 && parts[0] == "src") return parts[1];
  if (parts.size() >= 4 && parts[0] == "include" && parts[1] == "rcvsim") return parts[2];
  return "";
}

void sortViolations(std::vector<Violation>& violations) {
  std::sort(violations.begin(), violations.end(), [](const Violation& a, const Violation& b) {
    return std::tie(a.file, a.line, a.message) < std::tie(b.file, b.line, b.message);
  });
}

// ---- C++ text ----------------------------------------------------------------------------------

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isSpace(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// 1'000'000: a quote inside a number is a digit separator, not a character literal
bool isDigitSeparator(std::string_view text, size_t quote) {
  size_t start = quote;
  while (start > 0 && (isIdentifierChar(text[start - 1]) || text[start - 1] == '\'')) --start;
  return start < quote && std::isdigit(static_cast<unsigned char>(text[start]));
}

// R"delim(...)delim", also with an encoding prefix (u8R, LR, uR, UR)
bool opensRawString(std::string_view text, size_t quote) {
  size_t start = quote;
  while (start > 0 && isIdentifierChar(text[start - 1])) --start;
  const std::string_view prefix = text.substr(start, quote - start);
  return prefix == "R" || prefix == "u8R" || prefix == "uR" || prefix == "UR" || prefix == "LR";
}

// index just past the literal opened at `open`; a C++ literal ends at the latest at its newline
size_t skipQuoted(std::string_view text, size_t open, bool multiline = false) {
  size_t i = open + 1;
  while (i < text.size() && text[i] != text[open] && (multiline || text[i] != '\n')) {
    i += text[i] == '\\' ? 2 : 1;
  }
  return std::min(i + 1, text.size());
}

size_t skipRawString(std::string_view text, size_t quote) {
  const size_t paren = text.find('(', quote + 1);
  if (paren == std::string_view::npos) return text.size();
  const std::string closing = ")" + std::string(text.substr(quote + 1, paren - quote - 1)) + "\"";
  const size_t end = text.find(closing, paren + 1);
  return end == std::string_view::npos ? text.size() : end + closing.size();
}

size_t skipLineComment(std::string_view text, size_t start) {
  size_t i = start;
  // a backslash before the newline continues the comment on the next line
  while (i < text.size() && (text[i] != '\n' || text[i - 1] == '\\')) ++i;
  return i;
}

// the text with comments and the inside of string and character literals turned into spaces;
// newlines and the quotes stay, so offsets and line numbers still match the original
std::string blankCommentsAndLiterals(std::string_view text) {
  std::string code(text);
  const auto blank = [&](size_t from, size_t to) {
    for (size_t k = from; k < to; ++k) {
      if (code[k] != '\n') code[k] = ' ';
    }
  };
  size_t i = 0;
  while (i < text.size()) {
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    size_t end = i + 1;
    if (text[i] == '/' && next == '/') {
      end = skipLineComment(text, i);
      blank(i, end);
    } else if (text[i] == '/' && next == '*') {
      const size_t close = text.find("*/", i + 2);
      end = close == std::string_view::npos ? text.size() : close + 2;
      blank(i, end);
    } else if (text[i] == '"' || (text[i] == '\'' && !isDigitSeparator(text, i))) {
      end =
          text[i] == '"' && opensRawString(text, i) ? skipRawString(text, i) : skipQuoted(text, i);
      blank(i + 1, end - 1);
    }
    i = end;
  }
  return code;
}

// calls visit(line number, offset of the line, line text) for each line
void forEachLine(std::string_view text,
                 const std::function<void(int, size_t, std::string_view)>& visit) {
  int line = 1;
  for (size_t start = 0; start <= text.size(); ++line) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    visit(line, start, text.substr(start, end - start));
    start = end + 1;
  }
}

struct Include {
  int line;
  std::string header;  // as written between the quotes or angle brackets
  bool angled;
};

// #include lines outside comments and literals
std::vector<Include> findIncludes(std::string_view text) {
  const std::string code = blankCommentsAndLiterals(text);
  std::vector<Include> includes;
  forEachLine(code, [&](int line, size_t offset, std::string_view code_line) {
    size_t at = code_line.find_first_not_of(" \t");
    if (at == std::string_view::npos || code_line[at] != '#') return;
    at = code_line.find_first_not_of(" \t", at + 1);
    if (at == std::string_view::npos || code_line.substr(at, 7) != "include") return;
    at = code_line.find_first_not_of(" \t", at + 7);
    if (at == std::string_view::npos || (code_line[at] != '<' && code_line[at] != '"')) return;
    // the blanked line lost the quoted name: read it from the original at the same offset
    const std::string_view original = std::string_view(text).substr(offset, code_line.size());
    const bool angled = code_line[at] == '<';
    const size_t close = original.find(angled ? '>' : '"', at + 1);
    if (close == std::string_view::npos) return;
    includes.push_back({line, std::string(original.substr(at + 1, close - at - 1)), angled});
  });
  return includes;
}

// ---- finding function bodies -------------------------------------------------------------------

// preprocessor lines (with their continuations) hold braces that are no scopes: blank them
void blankPreprocessorLines(std::string& code) {
  bool continued = false;
  forEachLine(code, [&](int, size_t offset, std::string_view line) {
    const size_t first = line.find_first_not_of(" \t");
    const bool directive = continued || (first != std::string_view::npos && line[first] == '#');
    continued = directive && !line.empty() && line.back() == '\\';
    if (directive) std::fill_n(code.begin() + offset, line.size(), ' ');
  });
}

std::string_view trimRight(std::string_view text) {
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

bool endsWithWord(std::string_view text, std::string_view word) {
  return text.ends_with(word) &&
         (text.size() == word.size() || !isIdentifierChar(text[text.size() - word.size() - 1]));
}

// offsets of the characters at bracket depth 0, where depth counts (), [] and {}
std::vector<size_t> topLevelOffsets(std::string_view text) {
  std::vector<size_t> offsets;
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    // a group's own brackets count as top level, so "f(x)" has its ')' there
    if (text[i] == ')' || text[i] == ']' || text[i] == '}') depth = std::max(depth - 1, 0);
    if (depth == 0) offsets.push_back(i);
    if (text[i] == '(' || text[i] == '[' || text[i] == '{') ++depth;
  }
  return offsets;
}

// offset of the '(' that `close` (a ')') closes, npos when unbalanced
size_t matchingOpenParen(std::string_view text, size_t close) {
  int depth = 0;
  for (size_t i = close + 1; i-- > 0;) {
    if (text[i] == ')') ++depth;
    if (text[i] == '(' && --depth == 0) return i;
  }
  return std::string_view::npos;
}

// "template <class T> struct X" -> "struct X", so template defaults do not look like `= {`
std::string_view stripTemplateHeaders(std::string_view head) {
  while (true) {
    const size_t start = head.find_first_not_of(" \t\n");
    if (start == std::string_view::npos || head.substr(start, 8) != "template") return head;
    const size_t open = head.find('<', start);
    if (open == std::string_view::npos) return head;
    int depth = 0;
    size_t i = open;
    for (; i < head.size(); ++i) {
      if (head[i] == '<') ++depth;
      if (head[i] == '>' && --depth == 0) break;
    }
    if (i == head.size()) return head;
    head.remove_prefix(i + 1);
  }
}

// cuts the qualifiers that may follow a parameter list: const, noexcept(...), override, &&...
std::string_view stripQualifiers(std::string_view text) {
  static const std::vector<std::string_view> qualifiers = {
      "const", "volatile", "noexcept", "override", "final", "mutable", "try"};
  while (true) {
    text = trimRight(text);
    const auto word = std::find_if(qualifiers.begin(), qualifiers.end(),
                                   [&](std::string_view q) { return endsWithWord(text, q); });
    if (word != qualifiers.end()) {
      text.remove_suffix(word->size());
    } else if (text.ends_with('&')) {
      text.remove_suffix(1);
    } else if (text.ends_with(')')) {
      const size_t open = matchingOpenParen(text, text.size() - 1);
      if (open == std::string_view::npos) return text;
      const std::string_view before = trimRight(text.substr(0, open));
      if (!endsWithWord(before, "noexcept") && !endsWithWord(before, "throw")) return text;
      text = before.substr(0, before.size() - (before.ends_with("throw") ? 5 : 8));
    } else {
      return text;
    }
  }
}

// the identifier before a parameter list: "Renderer::draw", "operator==", "lambda", "TEST"
std::string nameBefore(std::string_view prefix) {
  prefix = trimRight(prefix);
  if (prefix.ends_with(']')) return "lambda";
  static const std::regex operator_name(R"(\b((?:[\w~]+\s*::\s*)*operator\b.*)$)");
  std::match_results<std::string_view::const_iterator> match;
  if (std::regex_search(prefix.begin(), prefix.end(), match, operator_name)) return match[1];
  if (prefix.ends_with('>')) {  // explicit specialisation: drop the template arguments
    int depth = 0;
    size_t i = prefix.size();
    while (i-- > 0) {
      if (prefix[i] == '>') ++depth;
      if (prefix[i] == '<' && --depth == 0) break;
    }
    if (i == std::string_view::npos) return "";
    prefix = trimRight(prefix.substr(0, i));
  }
  size_t start = prefix.size();
  while (start > 0 && (isIdentifierChar(prefix[start - 1]) || prefix[start - 1] == ':' ||
                       prefix[start - 1] == '~')) {
    --start;
  }
  return std::string(prefix.substr(start));
}

// the function's name when the head before a '{' ends a function signature, else nothing
std::optional<std::string> functionName(std::string_view head) {
  static const std::vector<std::string_view> not_functions = {
      "if",     "for",      "while",   "switch",   "catch",         "return",
      "sizeof", "decltype", "alignas", "requires", "static_assert", "__attribute__"};
  const std::vector<size_t> top = topLevelOffsets(head);
  const auto at = [&](size_t i, char c) { return i < head.size() && head[i] == c; };
  // a trailing return type "-> T" comes after the parameter list
  const auto first_paren =
      std::find_if(top.begin(), top.end(), [&](size_t i) { return at(i, ')'); });
  for (auto it = top.rbegin(); first_paren != top.end() && it != top.rend() && *it > *first_paren;
       ++it) {
    if (at(*it, '-') && at(*it + 1, '>')) {
      head = head.substr(0, *it);
      break;
    }
  }
  // a constructor's initialiser list ": a_(x), b_{y}" too; one ending in a name is still open
  // and its '{' belongs to a member's braced initialiser
  for (size_t i : top) {
    if (i >= head.size() || !at(i, ':') || at(i + 1, ':') || (i > 0 && at(i - 1, ':'))) continue;
    const std::string_view initialisers = trimRight(head.substr(i + 1));
    if (!initialisers.ends_with(')') && !initialisers.ends_with('}')) return std::nullopt;
    head = head.substr(0, i);
    break;
  }
  const std::string_view signature = stripQualifiers(head);
  if (!signature.ends_with(')')) return std::nullopt;
  const size_t open = matchingOpenParen(signature, signature.size() - 1);
  if (open == std::string_view::npos) return std::nullopt;
  std::string name = nameBefore(signature.substr(0, open));
  if (name.empty() || contains(not_functions, name)) return std::nullopt;
  return name;
}

// namespace, class, struct, union and extern "C" braces hold definitions; enum and initialiser
// braces do not
bool opensContainer(std::string_view head) {
  static const std::regex namespace_or_linkage(R"(^\s*((inline\s+)?namespace\b|extern\s*"))");
  static const std::regex enumeration(R"(\benum\b)");
  static const std::regex class_key(R"(\b(class|struct|union)\b)");
  const std::string text(head);
  if (std::regex_search(text, namespace_or_linkage)) return true;
  if (std::regex_search(text, enumeration) || !std::regex_search(text, class_key)) return false;
  const std::vector<size_t> top = topLevelOffsets(head);
  return std::none_of(top.begin(), top.end(), [&](size_t i) { return head[i] == '='; });
}

struct FunctionSpan {
  std::string name;
  int first_line;
  int last_line;
};

// A function runs from the first line of its head (template line, attributes and return type
// included) to its closing brace, both inclusive: that is what a reader scrolls through.
// `code` has comments, literals and preprocessor lines blanked.
std::vector<FunctionSpan> findFunctions(std::string_view code) {
  enum class Kind { Container, Function, Initialiser, Nested };
  struct Scope {
    Kind kind;
    std::string head;  // a function's name, an initialiser's head to continue after it closes
    int head_line;
  };
  std::vector<FunctionSpan> functions;
  std::vector<Scope> scopes;  // empty at file scope, which is a container too
  std::string head;           // the text since the last ';', '{' or '}' at container scope
  int head_line = 0;          // line of the head's first character, 0 while it is blank
  int line = 1;
  for (const char c : code) {
    if (c == '\n') ++line;
    const bool in_container = scopes.empty() || scopes.back().kind == Kind::Container;
    if (c == '{' && !in_container) {
      scopes.push_back({Kind::Nested, "", 0});
    } else if (c == '{') {
      const int first_line = head_line == 0 ? line : head_line;
      if (std::optional<std::string> name = functionName(stripTemplateHeaders(head))) {
        scopes.push_back({Kind::Function, *name, first_line});
      } else if (opensContainer(stripTemplateHeaders(head))) {
        scopes.push_back({Kind::Container, "", 0});
      } else {
        scopes.push_back({Kind::Initialiser, head, head_line});
      }
      head.clear();
      head_line = 0;
    } else if (c == '}' && !scopes.empty()) {
      const Scope scope = scopes.back();
      scopes.pop_back();
      if (scope.kind == Kind::Function) functions.push_back({scope.head, scope.head_line, line});
      // `int a[] = {...};` and `b_{y}` in an initialiser list go on to the ';' or the body, while
      // the handler `catch (...) {...}` of a function-try-block ends there
      const bool continues =
          scope.kind == Kind::Initialiser && !trimRight(scope.head).ends_with(')');
      head = continues ? scope.head + "{}" : "";
      head_line = continues ? scope.head_line : 0;
    } else if (!in_container) {
      continue;
    } else if (c == ';' || (c == ':' && (endsWithWord(trimRight(head), "public") ||
                                         endsWithWord(trimRight(head), "protected") ||
                                         endsWithWord(trimRight(head), "private")))) {
      head.clear();
      head_line = 0;
    } else {
      head += c;
      if (head_line == 0 && !isSpace(c)) head_line = line;
    }
  }
  return functions;
}

// ---- CMake text --------------------------------------------------------------------------------

struct CmakeArgument {
  std::string text;
  int line;
};

struct CmakeCommand {
  std::string name;  // lower-case: CMake command names ignore case
  std::vector<CmakeArgument> arguments;
};

// index past the comment at `hash`: "#[[...]]" (or "#[=[...]=]") or to the end of the line
size_t skipCmakeComment(std::string_view text, size_t hash) {
  const size_t second_bracket = text.find_first_not_of('=', hash + 2);
  if (text.substr(hash, 2) == "#[" && second_bracket < text.size() && text[second_bracket] == '[') {
    std::string closing(second_bracket - hash, '=');  // "]", as many '=' as opened, "]"
    closing.front() = closing.back() = ']';
    const size_t close = text.find(closing, second_bracket);
    return close == std::string_view::npos ? text.size() : close + closing.size();
  }
  const size_t end = text.find('\n', hash);
  return end == std::string_view::npos ? text.size() : end;
}

// command invocations with their arguments; nested parentheses only separate arguments
std::vector<CmakeCommand> parseCmake(std::string_view text) {
  std::vector<CmakeCommand> commands;
  int line = 1;
  const auto advance = [&](size_t from, size_t to) {
    line += static_cast<int>(std::count(text.begin() + from, text.begin() + to, '\n'));
    return to;
  };
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '#') {
      i = advance(i, skipCmakeComment(text, i));
      continue;
    }
    if (!std::isalpha(static_cast<unsigned char>(text[i])) && text[i] != '_') {
      i = advance(i, i + 1);
      continue;
    }
    size_t end = i;
    while (end < text.size() && isIdentifierChar(text[end])) ++end;
    CmakeCommand command{std::string(text.substr(i, end - i)), {}};
    std::transform(command.name.begin(), command.name.end(), command.name.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    i = text.find_first_not_of(" \t", end);
    if (i == std::string_view::npos || text[i] != '(') continue;
    int depth = 0;
    std::string argument;
    int argument_line = line;
    const auto finish_argument = [&] {
      if (!argument.empty()) command.arguments.push_back({argument, argument_line});
      argument.clear();
    };
    do {
      const char c = text[i];
      if (c == '"' || c == '#' || c == '(' || c == ')' || isSpace(c)) finish_argument();
      if (c == '(') ++depth;
      if (c == ')') --depth;
      if (c == '#') {
        i = advance(i, skipCmakeComment(text, i));
      } else if (c == '"') {
        argument_line = line;
        const size_t close = skipQuoted(text, i, true);
        argument = std::string(text.substr(i + 1, close - i - 2));
        i = advance(i, close);
      } else {
        if (!isSpace(c) && c != '(' && c != ')') {
          if (argument.empty()) argument_line = line;
          argument += c;
        }
        i = advance(i, i + 1);
      }
    } while (i < text.size() && depth > 0);
    commands.push_back(std::move(command));
  }
  return commands;
}

// a target from add_library or add_executable
struct CmakeTarget {
  std::string module;  // the module whose folder defines it
  std::vector<std::string> sources;
};

// whether the target is built only from the .cpp files of headers the rule's module may include,
// as a vehicle_settings library is for render
bool implementsAllowedHeaders(const ModuleRule& rule, const CmakeTarget& target) {
  const auto allowed = [&](const std::string& source) {
    return std::any_of(rule.headers.begin(), rule.headers.end(), [&](std::string_view header) {
      const fs::path path(header);  // rcvsim/<module>/<name>.h
      return std::next(path.begin())->string() == target.module &&
             fs::path(source).filename() == path.stem().string() + ".cpp";
    });
  };
  return !target.sources.empty() &&
         std::all_of(target.sources.begin(), target.sources.end(), allowed);
}

struct CmakeFile {
  std::string path;    // "src/render/CMakeLists.txt"
  std::string folder;  // "src/render"
  std::string module;  // "render"
  std::vector<CmakeCommand> commands;
};

// every add_library and add_executable, by name; a target belongs to the module whose folder
// defines it
std::map<std::string, CmakeTarget> collectTargets(const std::vector<CmakeFile>& files) {
  static const std::vector<std::string_view> keywords = {
      "STATIC", "SHARED", "MODULE",           "OBJECT", "INTERFACE",    "IMPORTED",
      "GLOBAL", "ALIAS",  "EXCLUDE_FROM_ALL", "WIN32",  "MACOSX_BUNDLE"};
  std::map<std::string, CmakeTarget> targets;
  for (const CmakeFile& file : files) {
    for (const CmakeCommand& command : file.commands) {
      if ((command.name != "add_library" && command.name != "add_executable") ||
          command.arguments.empty()) {
        continue;
      }
      CmakeTarget& target = targets[command.arguments[0].text];
      target.module = file.module;
      for (size_t k = 1; k < command.arguments.size(); ++k) {
        const std::string& text = command.arguments[k].text;
        if (!contains(keywords, text)) target.sources.push_back(text);
      }
    }
  }
  return targets;
}

// the root-relative folder an include directory names, nothing when it cannot be told
std::optional<fs::path> resolveDirectory(std::string item, const std::string& folder) {
  static const std::regex build_interface(R"(^\$<BUILD_INTERFACE:(.*)>$)");
  std::smatch match;
  if (std::regex_match(item, match, build_interface)) item = match[1];
  // the variables that name this CMakeLists.txt's folder or the root
  const std::vector<std::pair<std::string_view, std::string>> variables = {
      {"${CMAKE_CURRENT_SOURCE_DIR}", folder},
      {"${CMAKE_CURRENT_LIST_DIR}", folder},
      {"${CMAKE_SOURCE_DIR}", "."},
      {"${PROJECT_SOURCE_DIR}", "."}};
  for (const auto& [variable, value] : variables) {
    if (item.starts_with(variable)) {
      return fs::path(value + item.substr(variable.size())).lexically_normal();
    }
  }
  // other variables and generator expressions ($<INSTALL_INTERFACE:...>) and absolute paths
  if (item.find('$') != std::string::npos || fs::path(item).is_absolute()) return std::nullopt;
  return (fs::path(folder) / item).lexically_normal();
}

bool isCmakeKeyword(std::string_view text) {
  static const std::vector<std::string_view> keywords = {
      "PUBLIC", "PRIVATE", "INTERFACE", "LINK_PUBLIC", "LINK_PRIVATE", "LINK_INTERFACE_LIBRARIES",
      "SYSTEM", "BEFORE",  "AFTER",     "debug",       "optimized",    "general"};
  return contains(keywords, text);
}

void checkIncludeDirectories(const CmakeFile& file, const CmakeCommand& command,
                             std::vector<Violation>& violations) {
  std::string scope;
  for (size_t k = 1; k < command.arguments.size(); ++k) {
    const CmakeArgument& argument = command.arguments[k];
    if (argument.text == "PUBLIC" || argument.text == "INTERFACE" || argument.text == "PRIVATE") {
      scope = argument.text;
    }
    if (isCmakeKeyword(argument.text) || scope == "PRIVATE" || scope.empty()) continue;
    const std::optional<fs::path> directory = resolveDirectory(argument.text, file.folder);
    if (!directory || directory->empty() || *directory->begin() != "src") continue;
    violations.push_back({file.path, argument.line,
                          command.arguments[0].text + " exports the src folder " +
                              directory->generic_string() + " (" + scope + " " + argument.text +
                              "); public headers belong under include/rcvsim/"});
  }
}

// "$<LINK_ONLY:rcvsim_core>" -> "rcvsim_core"
std::string linkedName(const std::string& argument) {
  if (!argument.starts_with("$<") || !argument.ends_with('>')) return argument;
  const size_t colon = argument.rfind(':');
  if (colon == std::string::npos) return argument;
  std::string name = argument.substr(colon + 1);
  while (name.ends_with('>')) name.pop_back();
  return name;
}

void checkLinks(const CmakeFile& file, const CmakeCommand& command,
                const std::map<std::string, CmakeTarget>& targets,
                std::vector<Violation>& violations) {
  const std::string& target = command.arguments[0].text;
  const auto defined = targets.find(target);
  const std::string module = defined == targets.end() ? file.module : defined->second.module;
  const ModuleRule* rule = findModuleRule(module);
  if (rule == nullptr) return;
  const std::string user = target + " (" + module + ")";
  for (size_t k = 1; k < command.arguments.size(); ++k) {
    const CmakeArgument& argument = command.arguments[k];
    const std::string name = linkedName(argument.text);
    if (isCmakeKeyword(name) || name == "rcvsim_warnings" || name == "rcvsim_stb") continue;
    std::string problem;
    if (const LibraryRule* library = libraryOfLinkTarget(name)) {
      if (!contains(library->modules, module)) {
        problem = user + " may not link " + name + " (" + std::string(library->library) +
                  " is allowed only in " + join(library->modules) + ")";
      }
    } else if (name.starts_with("rcvsim_")) {
      const auto used = targets.find(name);
      if (used == targets.end()) {
        problem = user + " links " + name + ", which no CMakeLists.txt under src/ defines";
      } else if (!allowsModule(*rule, used->second.module) &&
                 !implementsAllowedHeaders(*rule, used->second)) {
        problem = user + " may not link " + name + " (" + used->second.module +
                  "; allowed: " + allowedLinks(*rule) + ")";
      }
    }
    if (!problem.empty()) violations.push_back({file.path, argument.line, problem});
  }
}

}  // namespace

std::string Violation::describe() const {
  return file + ":" + std::to_string(line) + ": " + message;
}

std::vector<Violation> checkIncludeDirection(const fs::path& root) {
  std::vector<Violation> violations;
  for (const SourceFile& file : readFiles(root, {"src", "include"}, isSource)) {
    const std::string module = moduleOf(file.path);
    const ModuleRule* rule = findModuleRule(module);
    if (rule == nullptr || rule->unrestricted) continue;
    for (const Include& include : findIncludes(file.text)) {
      // other quoted includes are headers of the same folder
      if (!include.header.starts_with(kProjectPrefix)) continue;
      const size_t start = kProjectPrefix.size();
      const std::string used =
          include.header.substr(start, include.header.find('/', start) - start);
      if (allowsModule(*rule, used) || contains(rule->headers, include.header)) continue;
      violations.push_back({file.path, include.line,
                            module + " may not include " + include.header +
                                " (allowed: " + allowedIncludes(*rule) + ")"});
    }
  }
  sortViolations(violations);
  return violations;
}

std::vector<Violation> checkThirdPartyHeaders(const fs::path& root) {
  std::vector<Violation> violations;
  for (const SourceFile& file : readFiles(root, {"src", "include"}, isSource)) {
    const std::string module = moduleOf(file.path);
    const bool public_header = file.path.starts_with("include/");
    for (const Include& include : findIncludes(file.text)) {
      const LibraryRule* library = libraryOfHeader(include.header, include.angled);
      if (library == nullptr) continue;
      if (public_header ? contains(library->public_modules, module)
                        : contains(library->modules, module))
        continue;
      const std::string written =
          include.angled ? "<" + include.header + ">" : "\"" + include.header + "\"";
      const std::string name(library->library);
      const std::string user = module.empty() ? "a file outside the modules" : module;
      violations.push_back(
          {file.path, include.line,
           public_header
               ? "public header may not include " + written + " (" + name + "); keep it in src/"
               : user + " may not include " + written + " (" + name + " is allowed only in " +
                     join(library->modules) + ")"});
    }
  }
  sortViolations(violations);
  return violations;
}

std::vector<Violation> checkUniqueHeaderNames(const fs::path& root) {
  std::map<std::string, std::vector<std::string>> paths_by_name;
  for (const SourceFile& file : readFiles(root, {"src", "include"}, isHeader)) {
    paths_by_name[fs::path(file.path).filename().string()].push_back(file.path);
  }
  std::vector<Violation> violations;
  for (const auto& [name, paths] : paths_by_name) {
    for (const std::string& path : paths) {
      std::string others;
      for (const std::string& other : paths) {
        if (other != path) others += (others.empty() ? "" : ", ") + other;
      }
      if (!others.empty()) {
        violations.push_back({path, 1, "header name " + name + " is also used by " + others});
      }
    }
  }
  sortViolations(violations);
  return violations;
}

std::vector<Violation> checkCmakeTargets(const fs::path& root) {
  std::vector<CmakeFile> files;
  const auto is_cmake_lists = [](const fs::path& path) {
    return path.filename() == "CMakeLists.txt";
  };
  for (const SourceFile& file : readFiles(root, {"src"}, is_cmake_lists)) {
    files.push_back({file.path, fs::path(file.path).parent_path().generic_string(),
                     moduleOf(file.path), parseCmake(file.text)});
  }
  const std::map<std::string, CmakeTarget> targets = collectTargets(files);
  std::vector<Violation> violations;
  for (const CmakeFile& file : files) {
    for (const CmakeCommand& command : file.commands) {
      if (command.arguments.empty()) continue;
      if (command.name == "target_include_directories") {
        checkIncludeDirectories(file, command, violations);
      } else if (command.name == "target_link_libraries") {
        checkLinks(file, command, targets, violations);
      }
    }
  }
  sortViolations(violations);
  return violations;
}

std::vector<Violation> checkFunctionLength(const fs::path& root) {
  std::vector<Violation> violations;
  for (const SourceFile& file : readFiles(root, {"src"}, isSource)) {
    std::string code = blankCommentsAndLiterals(file.text);
    blankPreprocessorLines(code);
    for (const FunctionSpan& function : findFunctions(code)) {
      const int length = function.last_line - function.first_line + 1;
      if (length <= kMaxFunctionLines) continue;
      violations.push_back({file.path, function.first_line,
                            "function " + function.name + " is " + std::to_string(length) +
                                " lines long (at most " + std::to_string(kMaxFunctionLines) + ")"});
    }
  }
  sortViolations(violations);
  return violations;
}

}  // namespace rcvsim::structure
