// The editor's camera over a scenario's ground: an orbit around a point on it or a plan view
// from straight above, and the pixel-to-ground and ground-to-pixel math of its picture (the
// renderer's perspective: vertical field of view, the frame's aspect).
#pragma once

#include <optional>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/math.h"
#include "rcvsim/render/view_pose.h"

namespace rcvsim {

/// A point of the picture (HUD pixels, from the top left).
struct ScreenPoint {
  float x = 0.0f;  ///< from the left edge
  float y = 0.0f;  ///< from the top edge
};

/// Where the editor looks from.
struct EditorCamera {
  Vec3 target = Vec3::Zero();  ///< the ground point it looks at (m)
  double yaw = -M_PI / 2;      ///< bearing from the target to the eye (rad; -pi/2: from the south)
  double pitch = 0.9;          ///< the eye's elevation above the target (rad)
  double distance = 45.0;      ///< from the target to the eye (m)
  bool top_down = false;       ///< a plan view, north up

  /// The pose the renderer draws.
  ViewPose pose() const;
  /// Turns the orbit by a drag of `dx`, `dy` pixels.
  void orbit(float dx, float dy);
  /// Moves the target by a drag of `dx`, `dy` pixels across a `height` pixel picture.
  void pan(float dx, float dy, int height);
  /// Moves the eye closer (`steps` > 0) or farther.
  void zoom(float steps);
};

/// Where a world point shows in a `width` x `height` picture of `pose`; none behind the eye.
std::optional<ScreenPoint> projectToScreen(const ViewPose& pose, int width, int height,
                                           const Vec3& point);
/// The unit direction of the ray from the eye through a pixel.
Vec3 rayThrough(const ViewPose& pose, int width, int height, ScreenPoint pixel);
/// Where a ray from `origin` first meets the ground, within 2 km; none when it does not.
std::optional<Vec3> groundHit(const Heightfield& ground, const Vec3& origin, const Vec3& direction);

}  // namespace rcvsim
