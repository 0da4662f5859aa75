#include "csv.h"

#include <string_view>

namespace rcvsim {

namespace {

bool looksLikeAFormula(const std::string& text) {
  return !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string::npos;
}

}  // namespace

std::string csvCell(const Json& value) {
  if (value.is_null()) return "";
  if (!value.is_string()) return value.dump();
  const std::string& text = value.get_ref<const std::string&>();
  std::string quoted = looksLikeAFormula(text) ? "\"'" : "\"";
  for (char c : text) {
    if (c == '"') quoted.push_back('"');  // a quote inside is doubled
    quoted.push_back(c);
  }
  quoted.push_back('"');
  return quoted;
}

std::string csvRow(const std::vector<Json>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out.push_back(',');
    out += csvCell(cells[i]);
  }
  out.push_back('\n');
  return out;
}

}  // namespace rcvsim
