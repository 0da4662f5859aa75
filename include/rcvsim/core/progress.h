// Progress of a long build, for a bar in the window or a line on the terminal.
#pragma once

#include <functional>
#include <string>

namespace rcvsim {

/// Told as a build goes: the stage starting now and the share of the whole already done (0..1).
/// May be called from the thread that builds; an empty function is never called.
using BuildProgress = std::function<void(const std::string& stage, double fraction)>;

}  // namespace rcvsim
