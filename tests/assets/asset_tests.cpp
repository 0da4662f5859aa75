// Tests of the committed glTF models (assets/models): they load through assimp the way the
// renderer loads them, carry the nodes the renderer looks up by name, match the physics rig's
// dimensions, and are byte for byte what rcvsim-assetgen writes.
#include <gtest/gtest.h>

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rcvsim/vehicle/vehicle_settings.h"

namespace {

// the model must match the rig it is drawn over
const rcvsim::TrackedVehicleSettings kRig;
const double kIdlerX = kRig.contactLength() / 2 + kRig.idler_offset;
const double kIdlerTop = kRig.idler_lift + 2 * kRig.idler_radius;

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

const fs::path kModels = fs::path(RCVSIM_SOURCE_DIR) / "assets" / "models";

const std::vector<std::string> kModelNames = {
    "vehicle", "operator", "wall_brick", "wall_wood", "wall_glass", "crate",    "barrel",
    "rock",    "tree",     "bush",       "grass",     "car",        "stretcher"};

constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;

// --- simulator frame helpers: glTF is Y-up; the simulator's frame is (x, -z, y) of it ---

struct P3 {
  double x = 0, y = 0, z = 0;
};

P3 toSim(const aiVector3D& v) {
  return {v.x, -v.z, v.y};
}

struct Box {
  P3 lo{1e30, 1e30, 1e30};
  P3 hi{-1e30, -1e30, -1e30};
  bool empty() const { return lo.x > hi.x; }
  void add(P3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  P3 size() const { return {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}; }
};

struct Model {
  std::unique_ptr<Assimp::Importer> importer = std::make_unique<Assimp::Importer>();
  const aiScene* scene = nullptr;
  std::string error;
};

Model load(const fs::path& file) {
  Model m;
  m.scene = m.importer->ReadFile(file.string(), kFlags);
  if (!m.scene) m.error = m.importer->GetErrorString();
  return m;
}

aiMatrix4x4 globalTransform(const aiNode* node) {
  aiMatrix4x4 g = node->mTransformation;
  for (const aiNode* p = node->mParent; p; p = p->mParent) g = p->mTransformation * g;
  return g;
}

// every vertex of `node`'s meshes (and its children's, if `deep`) in model space
void addVertices(const aiScene* s, const aiNode* node, bool deep, Box& box) {
  const aiMatrix4x4 g = globalTransform(node);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = s->mMeshes[node->mMeshes[i]];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) box.add(toSim(g * mesh->mVertices[v]));
  }
  if (deep) {
    for (unsigned c = 0; c < node->mNumChildren; ++c) addVertices(s, node->mChildren[c], true, box);
  }
}

Box modelBox(const Model& m) {
  Box b;
  addVertices(m.scene, m.scene->mRootNode, true, b);
  return b;
}

Box nodeBox(const Model& m, const char* name) {
  Box b;
  const aiNode* n = m.scene->mRootNode->FindNode(name);
  if (n) addVertices(m.scene, n, false, b);
  return b;
}

P3 nodePosition(const aiNode* n) {
  const aiMatrix4x4 g = globalTransform(n);
  return toSim(aiVector3D(g.a4, g.b4, g.c4));
}

// heading of a node's forward axis (local +x in the simulator frame, which is glTF's +X),
// degrees, positive to the right
double nodeHeadingDeg(const aiNode* n, double* vertical = nullptr) {
  const aiMatrix3x3 r(globalTransform(n));
  const P3 f = toSim(r * aiVector3D(1, 0, 0));
  if (vertical) *vertical = f.z;
  return std::atan2(-f.y, f.x) * 180.0 / kPi;
}

// all nodes, depth first
void collectNodes(const aiNode* n, std::vector<const aiNode*>& out) {
  out.push_back(n);
  for (unsigned c = 0; c < n->mNumChildren; ++c) collectNodes(n->mChildren[c], out);
}

std::string readFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

fs::path freshTempDir(const std::string& tag) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("rcvsim_asset_tests_" + tag + "_" +
                                                    std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir);
  return dir;
}

// ---------------------------------------------------------------- every model

class ModelFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelFile, LoadsThroughAssimp) {
  const fs::path file = kModels / (GetParam() + ".gltf");
  ASSERT_TRUE(fs::exists(file)) << file;
  const Model m = load(file);
  ASSERT_NE(m.scene, nullptr) << m.error;
  EXPECT_EQ(m.scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE, 0u);
  EXPECT_GE(m.scene->mNumMeshes, 1u);
  EXPECT_GE(m.scene->mNumMaterials, 1u);
  // the scene's single root node is named after the model
  EXPECT_NE(m.scene->mRootNode->FindNode(GetParam().c_str()), nullptr);
  for (unsigned i = 0; i < m.scene->mNumMeshes; ++i) {
    const aiMesh* mesh = m.scene->mMeshes[i];
    EXPECT_TRUE(mesh->HasNormals()) << mesh->mName.C_Str();
    EXPECT_TRUE(mesh->HasTextureCoords(0)) << mesh->mName.C_Str();
    EXPECT_GT(mesh->mNumFaces, 0u);
    EXPECT_EQ(mesh->mPrimitiveTypes, static_cast<unsigned>(aiPrimitiveType_TRIANGLE));
  }
}

TEST_P(ModelFile, IsSmallEnoughForTheSoftwareRasterizer) {
  const Model m = load(kModels / (GetParam() + ".gltf"));
  ASSERT_NE(m.scene, nullptr) << m.error;
  std::vector<const aiNode*> nodes;
  collectNodes(m.scene->mRootNode, nodes);
  std::size_t drawn = 0;
  for (const aiNode* n : nodes)
    for (unsigned i = 0; i < n->mNumMeshes; ++i)
      drawn += m.scene->mMeshes[n->mMeshes[i]]->mNumVertices;
  EXPECT_GT(drawn, 30u);
  EXPECT_LE(drawn, 4500u);
}

// flat shading: every corner's normal is the face's own, unit length, on the winding's side
TEST_P(ModelFile, NormalsAreFlatAndFollowTheWinding) {
  const Model m = load(kModels / (GetParam() + ".gltf"));
  ASSERT_NE(m.scene, nullptr) << m.error;
  int bad = 0, checked = 0;
  for (unsigned i = 0; i < m.scene->mNumMeshes; ++i) {
    const aiMesh* mesh = m.scene->mMeshes[i];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      ASSERT_EQ(face.mNumIndices, 3u);
      const aiVector3D a = mesh->mVertices[face.mIndices[0]];
      aiVector3D n =
          (mesh->mVertices[face.mIndices[1]] - a) ^ (mesh->mVertices[face.mIndices[2]] - a);
      if (n.Length() < 1e-7f) continue;  // too small to tell
      n.Normalize();
      ++checked;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D vn = mesh->mNormals[face.mIndices[k]];
        if (std::abs(vn.Length() - 1.0f) > 1e-3f || (vn * n) < 0.995f) ++bad;
      }
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_EQ(bad, 0);
}

TEST_P(ModelFile, StandsOnItsOrigin) {
  const Model m = load(kModels / (GetParam() + ".gltf"));
  ASSERT_NE(m.scene, nullptr) << m.error;
  const Box b = modelBox(m);
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR(b.lo.z, 0.0, 0.005) << "the model's lowest point is on the ground";
  if (GetParam() != "vehicle" && GetParam() != "operator") {
    // props: origin at the centre of the footprint
    EXPECT_NEAR((b.lo.x + b.hi.x) / 2, 0.0, 0.1);
    EXPECT_NEAR((b.lo.y + b.hi.y) / 2, 0.0, 0.1);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ModelFile, ::testing::ValuesIn(kModelNames),
                         [](const auto& info) { return info.param; });

TEST(Models, FolderHoldsExactlyTheKnownModels) {
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(kModels))
    if (e.path().extension() == ".gltf") found.insert(e.path().stem().string());
  EXPECT_EQ(found, std::set<std::string>(kModelNames.begin(), kModelNames.end()));
}

// ---------------------------------------------------------------- the vehicle

class Vehicle : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = load(kModels / "vehicle.gltf");
    ASSERT_NE(m_.scene, nullptr) << m_.error;
  }
  const aiNode* node(const std::string& name) const {
    return m_.scene->mRootNode->FindNode(name.c_str());
  }
  Model m_;
};

TEST_F(Vehicle, HasTheNamedNodes) {
  std::vector<std::string> names = {"vehicle",
                                    "hull",
                                    "track_left",
                                    "track_right",
                                    "idler_left_front",
                                    "idler_left_rear",
                                    "idler_right_front",
                                    "idler_right_rear",
                                    "spike",
                                    "shield",
                                    "carry_socket",
                                    "tow_anchor",
                                    "camera_rear_left",
                                    "camera_front_left",
                                    "camera_front",
                                    "camera_front_right",
                                    "camera_rear_right"};
  for (int i = 0; i < 6; ++i) {
    names.push_back("wheel_left_" + std::to_string(i));
    names.push_back("wheel_right_" + std::to_string(i));
  }
  for (const std::string& n : names) EXPECT_NE(node(n), nullptr) << n;
  // each track is its own mesh, so the renderer can scroll each one's u on its own
  const aiNode* l = node("track_left");
  const aiNode* r = node("track_right");
  ASSERT_TRUE(l && r);
  ASSERT_EQ(l->mNumMeshes, 1u);
  ASSERT_EQ(r->mNumMeshes, 1u);
  EXPECT_NE(l->mMeshes[0], r->mMeshes[0]);
}

TEST_F(Vehicle, BoundingBoxMatchesTheRig) {
  const Box b = modelBox(m_);
  EXPECT_NEAR(b.lo.x, -kIdlerX - kRig.idler_radius, 0.03);  // rear idler
  EXPECT_NEAR(b.hi.x, 2.50, 0.03);                          // spike tip: hull front 1.6 + 0.9
  EXPECT_NEAR(b.lo.y, -1.00, 0.02);                         // track outer edge: 0.8 + 0.2
  EXPECT_NEAR(b.hi.y, 1.00, 0.02);
  EXPECT_NEAR(b.lo.z, 0.00, 0.01);  // track contact line
  EXPECT_NEAR(b.hi.z, 1.80, 0.05);  // shield top

  const Box hull = nodeBox(m_, "hull");
  EXPECT_NEAR(hull.lo.x, -1.6, 0.02);
  EXPECT_NEAR(hull.hi.x, 1.6, 0.02);
  EXPECT_NEAR(hull.lo.y, -0.6, 0.02);
  EXPECT_NEAR(hull.hi.y, 0.6, 0.02);
  EXPECT_NEAR(hull.lo.z, 0.30, 0.02);
  EXPECT_NEAR(hull.hi.z, 1.20, 0.02);
}

TEST_F(Vehicle, TracksWrapWheelsAndIdlers) {
  for (const char* side : {"left", "right"}) {
    const double y = std::string(side) == "left" ? 0.8 : -0.8;
    const Box t = nodeBox(m_, (std::string("track_") + side).c_str());
    EXPECT_NEAR(t.lo.x, -kIdlerX - kRig.idler_radius, 0.01) << side;
    EXPECT_NEAR(t.hi.x, kIdlerX + kRig.idler_radius, 0.01) << side;
    EXPECT_NEAR(t.lo.y, y - 0.2, 0.005) << side;
    EXPECT_NEAR(t.hi.y, y + 0.2, 0.005) << side;
    EXPECT_NEAR(t.lo.z, 0.0, 0.005) << side;
    EXPECT_NEAR(t.hi.z, kIdlerTop, 0.01) << side;  // over the idlers
    for (int i = 0; i < 6; ++i) {
      const aiNode* w = node("wheel_" + std::string(side) + "_" + std::to_string(i));
      ASSERT_NE(w, nullptr);
      const P3 p = nodePosition(w);
      EXPECT_NEAR(p.x, 1.15 - 0.46 * i, 1e-4) << w->mName.C_Str();  // index 0 = front
      EXPECT_NEAR(p.y, y, 1e-4);
      EXPECT_NEAR(p.z, 0.20, 1e-4);
      // the visible wheel sits inside the belt: its radius plus the belt is the rig's 0.20
      const Box wb = nodeBox(m_, w->mName.C_Str());
      EXPECT_NEAR(wb.lo.z, 0.04, 0.01);
    }
    for (const char* end : {"front", "rear"}) {
      const aiNode* idler = node("idler_" + std::string(side) + "_" + end);
      ASSERT_NE(idler, nullptr);
      const P3 p = nodePosition(idler);
      EXPECT_NEAR(p.x, std::string(end) == "front" ? kIdlerX : -kIdlerX, 1e-4);
      EXPECT_NEAR(p.y, y, 1e-4);
      EXPECT_NEAR(p.z, kRig.idler_lift + kRig.idler_radius, 1e-4);
    }
  }
}

// u runs along the belt in metres, increasing the way the belt moves relative to the hull
// when driving forwards (backwards along the ground, forwards along the top)
TEST_F(Vehicle, TrackUVsRunAlongTheBelt) {
  for (const char* name : {"track_left", "track_right"}) {
    const aiNode* n = node(name);
    ASSERT_NE(n, nullptr);
    const aiMatrix4x4 g = globalTransform(n);
    const aiMesh* mesh = m_.scene->mMeshes[n->mMeshes[0]];
    ASSERT_TRUE(mesh->HasTextureCoords(0));
    double umin = 1e30, umax = -1e30;
    int ground = 0, top = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      std::array<P3, 3> p;
      std::array<double, 3> u;
      for (int k = 0; k < 3; ++k) {
        p[k] = toSim(g * mesh->mVertices[face.mIndices[k]]);
        u[k] = mesh->mTextureCoords[0][face.mIndices[k]].x;
        umin = std::min(umin, u[k]);
        umax = std::max(umax, u[k]);
      }
      const bool on_ground = std::all_of(p.begin(), p.end(), [](P3 q) { return q.z < 1e-4; });
      const bool on_top =
          std::all_of(p.begin(), p.end(), [](P3 q) { return q.z > kIdlerTop - 1e-4; });
      for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
          const double dx = p[b].x - p[a].x, du = u[b] - u[a];
          if (std::abs(dx) < 0.5) continue;
          if (on_ground) {
            EXPECT_NEAR(du, -dx, 1e-3) << name;
            ++ground;
          }
          if (on_top) {
            EXPECT_NEAR(du, dx, 1e-3) << name;
            ++top;
          }
        }
      }
    }
    EXPECT_GT(ground, 0) << name;
    EXPECT_GT(top, 0) << name;
    EXPECT_NEAR(umin, 0.0, 1e-4) << name;
    // belt length: 2.3 m ground run + 3.14 m top run + the ends round the idlers
    EXPECT_GT(umax, 7.0) << name;
    EXPECT_LT(umax, 8.5) << name;
  }
}

TEST_F(Vehicle, CamerasAreWhereTheRigMountsThem) {
  struct Cam {
    const char* name;
    P3 pos;
    double heading;
  };
  const Cam cams[] = {{"camera_rear_left", {-1.45, 0.55, 1.25}, -135.0},
                      {"camera_front_left", {1.45, 0.55, 1.25}, -45.0},
                      {"camera_front", {1.65, 0.0, 1.20}, 0.0},
                      {"camera_front_right", {1.45, -0.55, 1.25}, 45.0},
                      {"camera_rear_right", {-1.45, -0.55, 1.25}, 135.0}};
  for (const Cam& c : cams) {
    const aiNode* n = node(c.name);
    ASSERT_NE(n, nullptr) << c.name;
    const P3 p = nodePosition(n);
    EXPECT_NEAR(p.x, c.pos.x, 1e-3) << c.name;
    EXPECT_NEAR(p.y, c.pos.y, 1e-3) << c.name;
    EXPECT_NEAR(p.z, c.pos.z, 1e-3) << c.name;
    double vertical = 1.0;
    EXPECT_NEAR(nodeHeadingDeg(n, &vertical), c.heading, 0.1) << c.name;
    EXPECT_NEAR(vertical, 0.0, 1e-4) << c.name;
    // a visible housing
    EXPECT_GE(n->mNumMeshes, 1u) << c.name;
  }
}

TEST_F(Vehicle, FittingsAreWhereTheRigUsesThem) {
  const Box spike = nodeBox(m_, "spike");
  EXPECT_NEAR(spike.hi.x, 1.6 + 0.9, 0.03);
  EXPECT_GT(spike.lo.z, 0.30);  // about bumper height, in front of the hull
  EXPECT_LT(spike.hi.z, 0.90);

  const Box shield = nodeBox(m_, "shield");
  EXPECT_NEAR(shield.lo.z, 1.20, 0.02);  // stands on the deck
  EXPECT_GT(shield.hi.z, 1.60);
  EXPECT_LT(shield.hi.x, 0.0);  // rear deck
  EXPECT_GT(shield.size().y, 1.0);

  const P3 socket = nodePosition(node("carry_socket"));
  EXPECT_LT(socket.x, 0.0);
  EXPECT_GT(socket.x, -1.6);
  EXPECT_NEAR(socket.z, 1.20, 0.01);

  const P3 tow = nodePosition(node("tow_anchor"));
  EXPECT_LT(tow.x, -1.6);  // behind the hull
  EXPECT_NEAR(tow.y, 0.0, 1e-3);
}

// ---------------------------------------------------------------- the other models

TEST(Car, HasATowAnchorAtItsFront) {
  const Model m = load(kModels / "car.gltf");
  ASSERT_NE(m.scene, nullptr) << m.error;
  const aiNode* tow = m.scene->mRootNode->FindNode("tow_anchor");
  ASSERT_NE(tow, nullptr);
  const Box b = modelBox(m);
  const P3 p = nodePosition(tow);
  EXPECT_GT(p.x, 1.9);
  EXPECT_NEAR(p.y, 0.0, 1e-3);
  EXPECT_LT(p.x, b.hi.x);
  EXPECT_NEAR(b.size().x, 4.0, 0.25);
  EXPECT_NEAR(b.size().y, 1.7, 0.1);
  EXPECT_NEAR(b.size().z, 1.4, 0.05);
}

TEST(Operator, IsAStandingPersonWithARemoteControl) {
  const Model m = load(kModels / "operator.gltf");
  ASSERT_NE(m.scene, nullptr) << m.error;
  for (const char* n :
       {"operator", "head", "torso", "pelvis", "arm_left_upper", "arm_left_lower",
        "arm_right_upper", "arm_right_lower", "leg_left", "leg_right", "remote_control"})
    EXPECT_NE(m.scene->mRootNode->FindNode(n), nullptr) << n;
  const Box b = modelBox(m);
  EXPECT_NEAR(b.hi.z, 1.80, 0.05);
  EXPECT_NEAR(nodeBox(m, "head").hi.z, 1.80, 0.05);
  const Box rc = nodeBox(m, "remote_control");
  EXPECT_GT(rc.lo.x, 0.1);  // held in front
  EXPECT_GT(rc.lo.z, 0.9);
  EXPECT_LT(rc.hi.z, 1.5);
}

TEST(Props, HaveThePhysicsDimensions) {
  struct Dim {
    const char* name;
    P3 size;
    double tol;
  };
  const Dim dims[] = {
      {"wall_brick", {2.0, 0.2, 2.0}, 0.005},  {"wall_wood", {2.0, 0.05, 2.0}, 0.005},
      {"wall_glass", {2.0, 0.02, 2.0}, 0.005}, {"crate", {1.0, 1.0, 1.0}, 0.005},
      {"barrel", {0.6, 0.6, 0.9}, 0.005},      {"stretcher", {2.0, 0.6, 0.4}, 0.05}};
  for (const Dim& d : dims) {
    const Model m = load(kModels / (std::string(d.name) + ".gltf"));
    ASSERT_NE(m.scene, nullptr) << d.name << ": " << m.error;
    const P3 s = modelBox(m).size();
    EXPECT_NEAR(s.x, d.size.x, d.tol) << d.name;
    EXPECT_NEAR(s.y, d.size.y, d.tol) << d.name;
    EXPECT_NEAR(s.z, d.size.z, d.tol) << d.name;
  }
  const auto sizeOf = [](const char* name) {
    const Model m = load(kModels / (std::string(name) + ".gltf"));
    EXPECT_NE(m.scene, nullptr) << name << ": " << m.error;
    return m.scene ? modelBox(m).size() : P3{};
  };
  const P3 rock = sizeOf("rock");
  for (double v : {rock.x, rock.y, rock.z}) {
    EXPECT_GT(v, 0.6);
    EXPECT_LT(v, 1.3);
  }
  EXPECT_NEAR(sizeOf("tree").z, 6.0, 0.3);
  EXPECT_GT(sizeOf("bush").z, 0.5);
  EXPECT_LT(sizeOf("bush").z, 1.3);
  EXPECT_GT(sizeOf("grass").z, 0.2);
  EXPECT_LT(sizeOf("grass").z, 0.7);
}

TEST(WallGlass, GlassIsAlphaBlended) {
  const Model m = load(kModels / "wall_glass.gltf");
  ASSERT_NE(m.scene, nullptr) << m.error;
  int blended = 0;
  for (unsigned i = 0; i < m.scene->mNumMaterials; ++i) {
    const aiMaterial* mat = m.scene->mMaterials[i];
    aiString mode;
    aiColor4D color(1, 1, 1, 1);
    if (mat->Get(AI_MATKEY_GLTF_ALPHAMODE, mode) == AI_SUCCESS &&
        std::string(mode.C_Str()) == "BLEND") {
      ASSERT_EQ(mat->Get(AI_MATKEY_BASE_COLOR, color), AI_SUCCESS);
      EXPECT_LT(color.a, 0.5f);
      ++blended;
    }
  }
  EXPECT_EQ(blended, 1);
}

// ---------------------------------------------------------------- the generator

TEST(Generator, RegeneratesTheCommittedFilesByteForByte) {
  const fs::path dir = freshTempDir("regen");
  const std::string cmd =
      "\"" + std::string(RCVSIM_ASSETGEN) + "\" \"" + dir.string() + "\" > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(dir)) written.insert(e.path().filename().string());
  std::set<std::string> committed;
  for (const auto& e : fs::directory_iterator(kModels))
    if (e.path().extension() == ".gltf") committed.insert(e.path().filename().string());
  EXPECT_EQ(written, committed);
  for (const std::string& name : written) {
    const std::string a = readFile(dir / name);
    const std::string b = readFile(kModels / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == b) << name << " differs from the committed one: regenerate assets/models "
                        << "(see assets/models/README.md)";
  }
  fs::remove_all(dir);
}

// The renderer relies on a bad file failing with a message, not a crash.
TEST(Assimp, CorruptGltfFailsWithAnErrorString) {
  const std::string good = readFile(kModels / "vehicle.gltf");
  ASSERT_GT(good.size(), 1000u);
  std::vector<std::pair<std::string, std::string>> cases;
  // truncated JSON: cut in the header, in the middle of the buffer, just before the end
  const std::size_t header = good.find("\"meshes\"");
  ASSERT_NE(header, std::string::npos);
  for (std::size_t cut : {header, good.size() / 2, good.size() - 3})
    cases.emplace_back("truncated_at_" + std::to_string(cut), good.substr(0, cut));
  // valid JSON, broken glTF: the embedded buffer is shorter than its byteLength
  {
    std::string t = good;
    const std::size_t data = t.find("base64,") + 7;
    const std::size_t end = t.find('"', data);
    ASSERT_NE(end, std::string::npos);
    const std::size_t keep = (end - data) / 2 / 4 * 4;
    t.erase(data + keep, end - data - keep);
    cases.emplace_back("short_buffer", t);
  }
  // valid JSON, broken glTF: a node refers to a mesh that is not there
  {
    std::string t = good;
    const std::size_t at = t.find("\"mesh\":0");
    ASSERT_NE(at, std::string::npos);
    t.replace(at, 8, "\"mesh\":999");
    cases.emplace_back("missing_mesh", t);
  }
  const fs::path dir = freshTempDir("corrupt");
  for (const auto& [name, text] : cases) {
    const fs::path bad = dir / (name + ".gltf");
    {
      std::ofstream f(bad, std::ios::binary);
      f.write(text.data(), static_cast<std::streamsize>(text.size()));
    }
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(bad.string(), kFlags);
    EXPECT_EQ(scene, nullptr) << name;
    EXPECT_GT(std::string(importer.GetErrorString()).size(), 0u) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
