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
    case EventKind::Impact:
      return "impact";
    case EventKind::Break:
      return "break";
    case EventKind::FragmentsExpired:
      return "fragments_expired";
    case EventKind::Attach:
      return "attach";
    case EventKind::Release:
      return "release";
    case EventKind::RopeTaut:
      return "rope_taut";
    case EventKind::ObjectiveDone:
      return "objective_done";
    case EventKind::ObjectiveFailed:
      return "objective_failed";
    case EventKind::RunFinished:
      return "run_finished";
  }
  return "unknown";
}

}  // namespace rcvsim
