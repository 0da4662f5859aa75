// report.html: the page an instructor opens in a browser, with the Chart.js library and the
// report's data inlined so that it needs no network and no other file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// Writes the self-contained report page for `report` (report.json's content) to `path`:
/// the template with Chart.js, the pages' checks (page_checks.js beside the template) and the
/// data inlined.
Status writeReportPage(const std::string& path, const nlohmann::json& report,
                       const std::string& template_path, const std::string& chart_js_path);

}  // namespace rcvsim
