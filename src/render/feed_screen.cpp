#include "feed_screen.h"

namespace rcvsim::render {

Result<std::unique_ptr<FeedScreen>> FeedScreen::create(int feeds, GLuint program) {
  Result<std::unique_ptr<VideoLink>> link = VideoLink::create(feeds);
  if (!link) return link.errors();
  return std::unique_ptr<FeedScreen>(new FeedScreen(std::move(link).value(), program));
}

FeedScreen::FeedScreen(std::unique_ptr<VideoLink> link, GLuint program)
    : link_(std::move(link)), textures_(size_t(link_->feeds())), program_(program) {
  glCreateVertexArrays(1, &vao_);
}

FeedScreen::~FeedScreen() {
  for (const Texture& t : textures_) glDeleteTextures(1, &t.id);
  glDeleteVertexArrays(1, &vao_);
}

void FeedScreen::update(double time, const LinkSnapshot& link, int active_feed) {
  link_->update(time, link, active_feed);
  for (int feed = 0; feed < link_->feeds(); ++feed) {
    const FeedView& view = link_->view(feed);
    Texture& t = textures_[size_t(feed)];
    if (view.image.width == 0 || view.revision == t.revision) continue;
    // a feed changes size when it moves between a slot and the main view
    if (view.image.width != t.width || view.image.height != t.height) {
      glDeleteTextures(1, &t.id);
      glCreateTextures(GL_TEXTURE_2D, 1, &t.id);
      glTextureStorage2D(t.id, 1, GL_RGBA8, view.image.width, view.image.height);
      glTextureParameteri(t.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(t.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(t.id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(t.id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      t.width = view.image.width;
      t.height = view.image.height;
    }
    glTextureSubImage2D(t.id, 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        view.image.rgba.data());
    t.revision = view.revision;
  }
}

bool FeedScreen::draw(int feed, const Rect& gl_rect) {
  if (feed < 0 || feed >= int(textures_.size()) || textures_[size_t(feed)].id == 0) return false;
  glViewport(gl_rect.x, gl_rect.y, gl_rect.w, gl_rect.h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_);
  glBindTextureUnit(0, textures_[size_t(feed)].id);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  return true;
}

std::vector<FeedBadge> FeedScreen::badges() const {
  std::vector<FeedBadge> out;
  for (int feed = 0; feed < link_->feeds(); ++feed) {
    const FeedView& view = link_->view(feed);
    FeedBadge badge;
    badge.age_s = view.age_s;
    switch (view.state) {
      case FeedState::Live:
        badge.kind = FeedBadge::Kind::Live;
        break;
      case FeedState::Stale:
        badge.kind = view.image.width ? FeedBadge::Kind::Stale : FeedBadge::Kind::NotSent;
        break;
      case FeedState::Waiting:
        badge.kind = FeedBadge::Kind::Waiting;
        break;
      case FeedState::NoSignal:
        badge.kind = FeedBadge::Kind::NoSignal;
        break;
    }
    out.push_back(badge);
  }
  return out;
}

}  // namespace rcvsim::render
