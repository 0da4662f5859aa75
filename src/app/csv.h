// CSV as a spreadsheet reads it safely: the one writer of every CSV table rcvsim exports.
#pragma once

#include <string>
#include <vector>

#include "json_values.h"

namespace rcvsim {

/// One cell: a number as JSON writes it, null as nothing, text quoted with its quotes doubled;
/// text a spreadsheet would take for a formula (it begins with =, +, -, @, a tab or a carriage
/// return: OWASP's CSV injection) behind a single quote, as text.
std::string csvCell(const Json& value);
/// A row of cells, ended by a newline.
std::string csvRow(const std::vector<Json>& cells);

}  // namespace rcvsim
