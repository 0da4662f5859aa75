// The models the generator writes, one function each (simulator frame, metres).
#pragma once

#include <vector>

#include "gltf_writer.h"

namespace rcvsim::assetgen {

Model makeVehicle();
Model makeOperator();
Model makeStretcher();
Model makeWallBrick();
Model makeWallWood();
Model makeWallGlass();
Model makeCrate();
Model makeBarrel();
Model makeRock();
Model makeTree();
Model makeBush();
Model makeGrass();
Model makeCar();

/// A tow eye on a mounting plate; origin at the eye, the plate's face at x = plate_x.
Mesh towAnchorMesh(double plate_x, int material);

/// Every model, in the order they are written.
std::vector<Model> allModels();

}  // namespace rcvsim::assetgen
