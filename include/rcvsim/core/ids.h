// Handles: plain values that name things owned elsewhere, never pointers into containers.
#pragma once

#include <cstdint>

namespace rcvsim {

/// An index into a table that only grows; the tag keeps handles of different tables apart.
template <typename Tag>
struct Handle {
  uint32_t index = UINT32_MAX;  ///< slot in its table; UINT32_MAX names nothing
  /// Whether the handle names anything.
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const Handle&) const = default;
};

/// A registered collision shape (see core/shape.h).
using ShapeId = Handle<struct ShapeTag>;
/// A registered model file a body is drawn with.
using MeshId = Handle<struct MeshTag>;
/// A scenario prop, by its place in the scenario's list.
using PropId = Handle<struct PropTag>;
/// A static obstacle, by its place in the world's list.
using ObstacleId = Handle<struct ObstacleTag>;
/// A plant or rock the vegetation rules placed, by its place in the plant list.
using PlantId = Handle<struct PlantTag>;
/// A scenario objective, by its place in the scenario's list.
using ObjectiveId = Handle<struct ObjectiveTag>;

/// A body in a physics world; stale handles (of destroyed bodies) are detected, never followed.
struct BodyId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  uint32_t generation = 0;      ///< bumped each time the slot is reused
  /// Whether the handle names a slot (it may still be stale).
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const BodyId&) const = default;
};

}  // namespace rcvsim
