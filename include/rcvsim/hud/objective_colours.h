// The colours every view gives an objective, by its state: the world's zone rings, beacons and
// target markers (render) and the HUD's objective list draw with the same ones, so a green
// beacon always means the line the HUD shows green. Packed as HudQuad::rgba (red in the lowest
// byte), opaque: each user sets its own opacity.
#pragma once

#include <cstdint>

namespace rcvsim {

/// Pending: not its turn yet, or waiting to be met (a quiet grey-white).
constexpr uint32_t kObjectivePendingRgba = 0xffe8e4e0u;  // (224, 228, 232)
/// Current: the goal to work on now (amber, like the active view's slot border: it reads
/// against both grass and sky, where cyan would melt into the sky).
constexpr uint32_t kObjectiveCurrentRgba = 0xff14beffu;  // (255, 190, 20)
/// Done: met.
constexpr uint32_t kObjectiveDoneRgba = 0xff5ae65au;  // (90, 230, 90)
/// Failed: failed for good.
constexpr uint32_t kObjectiveFailedRgba = 0xff3c46ffu;  // (255, 70, 60)
/// A no-go zone, whatever its state: red ...
constexpr uint32_t kNoGoZoneRgba = 0xff1e28f0u;  // (240, 40, 30)
/// ... striped with white, like barrier tape.
constexpr uint32_t kNoGoStripeRgba = 0xfff5f5f5u;  // (245, 245, 245)

}  // namespace rcvsim
