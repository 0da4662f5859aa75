#include "report_page.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <string_view>

#include "rcvsim/core/files.h"

namespace rcvsim {

namespace {

constexpr std::string_view kChartJsPlaceholder = "/*RCVSIM_CHART_JS*/";
constexpr std::string_view kReportPlaceholder = "/*RCVSIM_REPORT_JSON*/";
constexpr std::string_view kChecksPlaceholder = "/*RCVSIM_PAGE_CHECKS_JS*/";
// the pages' own checks, beside their templates
constexpr const char* kChecksFile = "page_checks.js";
constexpr size_t kMaxTemplateBytes = size_t(1) << 20;
constexpr size_t kMaxChartJsBytes = size_t(8) << 20;

// the reader's own words (missing, a folder, too large) and what to do about it
Result<std::string> readInput(const std::string& path, size_t max_bytes, const char* what,
                              const std::string& remedy) {
  Result<std::string> text = readFileLimited(path, max_bytes, what);
  if (text) return text;
  return Error{path, 0, 0, "", text.errors()[0].message + "; " + remedy};
}

// the library goes into a <script> as it is, so it must hold nothing that ends the element
bool fitsInScript(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; });
  return lower.find("</script") == std::string::npos && lower.find("<!--") == std::string::npos;
}

// the report as JSON that no string in it can end the <script> early with: '<', '>' and '&'
// as \u escapes, and U+2028 and U+2029, which older parsers take for line ends
std::string scriptSafeJson(const nlohmann::json& report) {
  // invalid UTF-8 in a name becomes U+FFFD rather than failing the whole page
  const std::string text = report.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool separator = c == '\xe2' && i + 2 < text.size() && text[i + 1] == '\x80' &&
                           (text[i + 2] == '\xa8' || text[i + 2] == '\xa9');
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (separator) {
      out += text[i + 2] == '\xa8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

struct Fill {
  size_t at;                     ///< where the placeholder starts in the template
  std::string_view placeholder;  ///< the text replaced
  std::string_view text;         ///< what replaces it
};

// every placeholder is found in the template itself, so text already put in (a prop's name that
// spells a placeholder) is never searched
std::string filled(std::string_view page, std::array<Fill, 3> fills) {
  std::sort(fills.begin(), fills.end(), [](const Fill& a, const Fill& b) { return a.at < b.at; });
  std::string out;
  out.reserve(page.size() + fills[0].text.size() + fills[1].text.size() + fills[2].text.size());
  size_t from = 0;
  for (const Fill& fill : fills) {
    out += page.substr(from, fill.at - from);
    out += fill.text;
    from = fill.at + fill.placeholder.size();
  }
  out += page.substr(from);
  return out;
}

}  // namespace

Status writeReportPage(const std::string& path, const nlohmann::json& report,
                       const std::string& template_path, const std::string& chart_js_path) {
  Result<std::string> page = readInput(template_path, kMaxTemplateBytes, "page template",
                                       "the report page template belongs in assets/report/");
  if (!page) return page.errors();
  Result<std::string> chart_js =
      readInput(chart_js_path, kMaxChartJsBytes, "Chart.js library", "install libjs-chart.js");
  if (!chart_js) return chart_js.errors();
  if (!fitsInScript(chart_js.value()))
    return Error{chart_js_path, 0, 0, "", "holds </script or <!--, so it cannot be inlined"};
  const std::string checks_path =
      (std::filesystem::path(template_path).parent_path() / kChecksFile).string();
  Result<std::string> checks = readInput(checks_path, kMaxTemplateBytes, "page checks",
                                         "it belongs beside the page templates in assets/report/");
  if (!checks) return checks.errors();
  if (!fitsInScript(checks.value()))
    return Error{checks_path, 0, 0, "", "holds </script or <!--, so it cannot be inlined"};
  for (std::string_view placeholder :
       {kChartJsPlaceholder, kReportPlaceholder, kChecksPlaceholder}) {
    if (page->find(placeholder) == std::string::npos)
      return Error{template_path, 0, 0, "",
                   "has no " + std::string(placeholder) + "; it is not the report page template"};
  }
  const std::string json = scriptSafeJson(report);
  return writeFileAtomically(
      path, filled(page.value(),
                   {Fill{page->find(kChartJsPlaceholder), kChartJsPlaceholder, chart_js.value()},
                    Fill{page->find(kReportPlaceholder), kReportPlaceholder, json},
                    Fill{page->find(kChecksPlaceholder), kChecksPlaceholder, checks.value()}}));
}

}  // namespace rcvsim
