#include "feed_pipeline.h"

#include <algorithm>

#include "gl_util.h"
#include "shaders.h"

namespace rcvsim::render {

FeedPipeline::FeedPipeline(std::unique_ptr<FeedScreen> screen, GLuint program, int cameras,
                           int width, int height)
    : screen_(std::move(screen)),
      program_(program),
      main_capture_(width, height),
      slot_pending_(size_t(cameras), -1.0) {}

FeedPipeline::~FeedPipeline() {
  screen_.reset();
  glDeleteProgram(program_);
}

Result<std::unique_ptr<FeedPipeline>> FeedPipeline::create(int cameras, int feed_width,
                                                           int screen_width, int screen_height) {
  auto program = buildProgram("feed", shaders::kFeedVertex, shaders::kFeedFragment);
  if (!program) return program.errors();
  Result<std::unique_ptr<FeedScreen>> screen = FeedScreen::create(cameras, program.value());
  if (!screen) {
    glDeleteProgram(program.value());
    return screen.errors();
  }
  const int w = std::max(16, feed_width);
  const int h = std::max(9, w * screen_height / screen_width);
  return std::unique_ptr<FeedPipeline>(
      new FeedPipeline(std::move(screen).value(), program.value(), cameras, w, h));
}

void FeedPipeline::exchange(const SimSnapshot& snap, int active_feed, const CameraAtlas& atlas,
                            const RenderTarget& last_atlas) {
  VideoLink& link = screen_->link();
  if (main_pending_.feed >= 0)
    link.send(main_pending_.feed, main_capture_.read(), main_pending_.time, snap.link, active_feed);
  main_pending_ = {};
  if (std::any_of(slot_pending_.begin(), slot_pending_.end(), [](double t) { return t >= 0; })) {
    const Image all = last_atlas.read();  // one read for every camera that sent
    for (int v = 0; v < int(slot_pending_.size()); ++v) {
      double& pending = slot_pending_[size_t(v)];
      if (pending < 0) continue;
      link.send(v, atlas.picture(all, v), pending, snap.link, active_feed);
      pending = -1.0;
    }
  }
  screen_->update(snap.time, snap.link, active_feed);
}

bool FeedPipeline::captureDue(int feed, const SimSnapshot& snap, int active_feed) {
  if (!screen_->link().due(feed, snap.time, snap.link, active_feed)) return false;
  if (feed == active_feed)
    main_pending_ = {feed, snap.time};
  else
    slot_pending_[size_t(feed)] = snap.time;
  return true;
}

void FeedPipeline::drawMain(int feed, const Rect& full) {
  const float black[4] = {0, 0, 0, 1};
  glClearBufferfv(GL_COLOR, 0, black);
  screen_->draw(feed, full);
}

void FeedPipeline::drawSlots(std::span<const std::pair<int, Rect>> slots) {
  for (const auto& [camera, r] : slots) {
    if (screen_->draw(camera, r)) continue;
    // no picture has come yet: black. The scissor is for this clear alone; left on, the last
    // view's rectangle clipped the feeds away and the slots showed the main view's sky.
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x, r.y, r.w, r.h);
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 0, black);
    glDisable(GL_SCISSOR_TEST);
  }
}

}  // namespace rcvsim::render
