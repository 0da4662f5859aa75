// The scene extractor (internal, no GL): a snapshot made into a frame's draw list. The vehicle's
// model parts follow its wheels and belts, the operator turns to face it, props are drawn as
// their models scaled to their boxes, debris and fragments as their shapes, ropes as a chain of
// thin boxes that sags when slack.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "draw_list.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim::render {

/// What the extractor is built from.
struct SceneExtractorSettings {
  std::string assets_dir;          ///< vehicle.gltf and operator.gltf; empty: boxes
  TrackedVehicleSettings vehicle;  ///< the rig the snapshot's wheels belong to
  SceneModel model;                ///< every shape and model file the bodies name
  Eigen::Vector3f operator_feet = Eigen::Vector3f::Zero();  ///< where the operator stands
};

/// Makes a draw list of each snapshot.
class SceneExtractor {
 public:
  /// Loads the vehicle's and the operator's models; fails naming the file that is bad.
  static Result<SceneExtractor> create(SceneExtractorSettings settings);

  /// Moves the belts on by the snapshot's time since the last call and fills `out` (cleared
  /// first) with everything that moves in it.
  void extract(const SimSnapshot& snapshot, DrawList& out);
  /// Simulation time of the last snapshot extracted (the plants sway by it); 0 before any.
  double time() const { return std::isnan(last_time_) ? 0.0 : last_time_; }

 private:
  // How a model part follows the rig.
  enum class Binding { Chassis, LeftBelt, RightBelt, Wheel };
  struct BoundPart {
    ModelPart part;  // wheels and idlers: positions relative to their axle centre
    Binding binding = Binding::Chassis;
    int side = 0;  // 0 left, 1 right
    int road = 0;  // road wheel from the front; -1 front idler, road_wheels_per_side rear idler
  };
  struct Hull {
    ModelPart mesh;
    Eigen::Vector3f centre, size;  // its box, the stand-in, in the shape's frame
  };
  struct PropModel {
    ModelData model;
    Eigen::Vector3f min = Eigen::Vector3f::Constant(1e30f);  // bounds in the model frame
    Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e30f);
    uint32_t stand_in_rgba = 0;  // the box's colour: its largest part's
  };

  explicit SceneExtractor(SceneExtractorSettings settings) : settings_(std::move(settings)) {}
  static std::vector<BoundPart> bindVehicleParts(const ModelData& model, int road_wheels);
  void placeVehicle(const VehicleSnapshot& vehicle, DrawList& out) const;
  void placeOperator(const Eigen::Vector3f& vehicle_at, DrawList& out) const;
  void placeBody(const BodySnapshot& body, DrawList& out);
  bool placeProp(const BodySnapshot& body, DrawList& out);
  void placeRope(const RopeSnapshot& rope, DrawList& out) const;
  const PropModel* propModel(MeshId mesh);
  const Hull& hull(ShapeId id);

  SceneExtractorSettings settings_;
  ModelPart cube_ = makeCube();
  ModelPart sphere_ = makeSphere();
  std::vector<BoundPart> vehicle_parts_;  // empty: boxes from the settings
  std::optional<ModelData> operator_model_;
  std::vector<std::optional<Hull>> hulls_;  // by ShapeId, built when first drawn
  // by MeshId, loaded on first use; a model that fails to load is warned of once and drawn as
  // its box
  std::vector<std::optional<PropModel>> prop_models_;
  std::vector<bool> prop_model_tried_;
  int detail_groups_ = 0;  // this frame's
  double last_time_ = std::nan("");
  float belt_left_ = 0, belt_right_ = 0;  // how far each belt has run (m)
};

}  // namespace rcvsim::render
