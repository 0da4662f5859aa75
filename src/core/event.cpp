#include "rcvsim/core/event.h"

namespace rcvsim {

const char* eventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::StabilityReset:
      return "stability_reset";
    case EventKind::BodyRemoved:
      return "body_removed";
    case EventKind::GearChanged:
      return "gear_changed";
    case EventKind::HandbrakeChanged:
      return "handbrake_changed";
  }
  return "unknown";
}

}  // namespace rcvsim
