#include "camera_atlas.h"

namespace rcvsim::render {

CameraAtlas::CameraAtlas(int views, int width, int height) : width_(width), height_(height) {
  for (RenderTarget& t : targets_) t = RenderTarget(width * views, height);
  for (auto& d : drawn_) d.assign(size_t(views), -1);
}

Image CameraAtlas::picture(const Image& atlas_image, int view) const {
  const Rect r = region(view);
  return atlas_image.crop(r.x, atlas_image.height - r.y - r.h, r.w, r.h);
}

}  // namespace rcvsim::render
