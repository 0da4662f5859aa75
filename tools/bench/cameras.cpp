// rcvsim-bench cameras: the paper's Fig. 4 matrix. Main view 1280x720 and 1920x1080, setups
// "1" (front only, which is active, so 1 pass), "3", "5", "5+third", camera views from
// 128x72 to 512x288. The vehicle drives the flip-flop autopilot in the default world; the
// snapshots are recorded once after the warm-up and replayed for every configuration, and the
// configurations are interleaved in small blocks because this machine's timings drift.
#include "cameras.h"
#include "canvas.h"

#include "rcvsim/core/random.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_util.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "station_bridge.h"
#include "station_watchers.h"

namespace rcvsim::bench {

namespace {

struct Size {
  int w, h;
  std::string text() const { return std::to_string(w) + "x" + std::to_string(h); }
};

struct Config {
  Size main, camera;
  std::string setup;
  Renderer* renderer = nullptr;
  int passes = 0;
  std::vector<std::vector<double>> ms;  // [repetition][frame]
  std::string link = "off";             // the radio link the feeds cross
  // per frame put on and taken off the link: [0] the main view's camera, [1] the small ones
  std::array<std::vector<double>, 2> encode_ms{}, decode_ms{};
  int watchers = -1;  // a station's clients watching it; -1: no station
  // per pass, in the order the renderer runs them: CPU and GPU times of every timed frame
  struct PassSamples {
    std::string name;
    std::vector<double> cpu_ms, gpu_ms;
  };
  std::vector<PassSamples> passes_ms;
  void samplePasses(const std::vector<PassTime>& times) {
    for (const PassTime& t : times) {
      auto it = std::find_if(passes_ms.begin(), passes_ms.end(),
                             [&](const PassSamples& p) { return p.name == t.name; });
      if (it == passes_ms.end()) it = passes_ms.insert(passes_ms.end(), {t.name, {}, {}});
      it->cpu_ms.push_back(t.cpu_ms);
      if (!std::isnan(t.gpu_ms)) it->gpu_ms.push_back(t.gpu_ms);
    }
  }
};

// the radio link of a --link mode, as a snapshot carries it: a clear signal, so what is
// measured is the codec's work, not the pictures lost
LinkSnapshot linkFor(const std::string& mode) {
  LinkSnapshot link;
  link.settings.kind = mode == "off"        ? LinkKind::Off
                       : mode == "analogue" ? LinkKind::Analogue
                                            : LinkKind::Digital;
  link.settings.single_feed = mode == "single";
  link.bandwidth_bps = link.settings.bandwidth_bps;
  // an analogue picture is degraded only below full signal: a fading one does that work
  link.quality = mode == "analogue" ? 0.5 : 1.0;
  link.margin_db = 20.0 * link.quality;
  return link;
}

// the codec times of the frames each feed sent and showed in the last render
void sampleCodec(Config& c, int active_view, std::vector<FeedStats>& last) {
  const VideoLink* link = c.renderer->videoLink();
  if (!link) return;
  last.resize(size_t(link->feeds()));
  for (int feed = 0; feed < link->feeds(); ++feed) {
    const FeedStats& now = link->stats(feed);
    FeedStats& before = last[size_t(feed)];
    const size_t kind = feed == active_view ? 0 : 1;
    if (now.frames_sent > before.frames_sent) c.encode_ms[kind].push_back(now.encode_ms);
    if (now.frames_shown > before.frames_shown) c.decode_ms[kind].push_back(now.decode_ms);
    before = now;
  }
}

// the median CPU and GPU time of each pass: {"scene": {"cpu": 0.4, "gpu": 0.1}, ...}; a GPU
// time is null where the driver keeps none
std::string passesJson(const Config& c) {
  std::ostringstream out;
  out << "{";
  for (size_t i = 0; i < c.passes_ms.size(); ++i) {
    const Config::PassSamples& p = c.passes_ms[i];
    out << (i ? ", " : "") << "\"" << p.name << "\": {\"cpu\": " << median(p.cpu_ms)
        << ", \"gpu\": ";
    if (p.gpu_ms.empty())
      out << "null";
    else
      out << median(p.gpu_ms);
    out << "}";
  }
  out << "}";
  return out.str();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p * double(v.size())))];
}

const char* kSetups[] = {"1", "3", "5", "5+third"};

// "WxH[,WxH...]" as sizes; none when a part is not two positive integers
std::optional<std::vector<Size>> sizesOf(const std::string& text) {
  std::vector<Size> sizes;
  std::istringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    Size size{0, 0};
    char x = 0, rest = 0;
    std::istringstream in(part);
    if (!(in >> size.w >> x >> size.h) || x != 'x' || in >> rest || size.w <= 0 || size.h <= 0 ||
        size.w > 8192 || size.h > 8192)
      return std::nullopt;
    sizes.push_back(size);
  }
  if (sizes.empty()) return std::nullopt;
  return sizes;
}

// ---- plot ----

Image plot(const std::vector<Config>& configs, const std::vector<Size>& mains,
           const std::vector<Size>& cameras, const std::vector<double>& medians) {
  const int panel_w = 620, panel_h = 460, margin = 70;
  Canvas canvas(panel_w * int(mains.size()), panel_h + 40);
  const uint32_t colors[] = {0xff2060d0u, 0xff20a040u, 0xff1080f0u, 0xffa03090u};
  double y_max = 40;
  for (double m : medians) y_max = std::max(y_max, m * 1.1);
  const double x_max = double(cameras.back().w) * cameras.back().h * 1.05;
  for (size_t p = 0; p < mains.size(); ++p) {
    const float left = float(p * panel_w + margin), right = float((p + 1) * panel_w - 20);
    const float top = 40, bottom = float(panel_h - 30);
    auto px = [&](double pixels) { return left + float(pixels / x_max) * (right - left); };
    auto py = [&](double ms) { return bottom - float(ms / y_max) * (bottom - top); };
    canvas.text("main view " + mains[p].text(), left + 150, 10, 0xff000000u);
    canvas.line(left, top, left, bottom, 0xff000000u, 2);
    canvas.line(left, bottom, right, bottom, 0xff000000u, 2);
    for (double ms = 0; ms <= y_max; ms += 10) {
      canvas.line(left - 5, py(ms), left, py(ms), 0xff000000u, 1);
      canvas.text(std::to_string(int(ms)), left - 40, py(ms) - 6, 0xff000000u);
    }
    for (const Size& c : cameras) {
      canvas.line(px(c.w * c.h), bottom, px(c.w * c.h), bottom + 5, 0xff000000u, 1);
      canvas.text(c.text(), px(c.w * c.h) - 30, bottom + 10, 0xff000000u, 1.5f);
    }
    for (const auto& [fps, label] :
         {std::pair{30.0, "30 FPS"}, {60.0, "60 FPS"}, {90.0, "90 FPS"}}) {
      if (1000.0 / fps > y_max) continue;
      canvas.line(left, py(1000.0 / fps), right, py(1000.0 / fps), 0xff808080u, 1, 4);
      canvas.text(label, right - 70, py(1000.0 / fps) - 16, 0xff606060u);
    }
    canvas.text("ms per frame", float(p * panel_w + 4), top - 24, 0xff000000u);
    canvas.text("pixels per camera view", left + 150, bottom + 26, 0xff000000u);
    for (int s = 0; s < 4; ++s) {
      float lx = 0, ly = 0;
      bool first = true;
      for (size_t i = 0; i < configs.size(); ++i) {
        const Config& c = configs[i];
        if (c.main.w != mains[p].w || c.setup != kSetups[s] || c.link != "off") continue;
        const float x = px(c.camera.w * c.camera.h), y = py(medians[i]);
        if (!first) canvas.line(lx, ly, x, y, colors[s], 3);
        canvas.fill(x - 4, y - 4, x + 4, y + 4, colors[s]);
        lx = x, ly = y, first = false;
      }
      canvas.fill(left + 20, top + 10 + s * 22, left + 44, top + 14 + s * 22, colors[s]);
      canvas.text(std::string("setup ") + kSetups[s], left + 52, top + 6 + s * 22, 0xff000000u);
    }
  }
  return canvas.image;
}

void usage() {
  std::printf(
      "usage: rcvsim-bench cameras [--frames N] [--warmup S] [--reps R] [--block B]\n"
      "                            [--out DIR] [--json FILE] [--quick] [--assets DIR]\n"
      "                            [--dust none|off|on|dense] [--vegetation on|off]\n"
      "                            [--link off|digital|analogue|single|all]\n"
      "                            [--main WxH[,WxH]] [--camera WxH[,WxH]] [--serial-passes]\n"
      "  --frames N   timed frames per configuration and repetition (default 40; paper 1000)\n"
      "  --warmup S   simulated seconds driven before recording (default 5, as the paper)\n"
      "  --reps R     repetitions (default 3; paper 5)\n"
      "  --block B    frames per configuration before switching to the next (default 5)\n"
      "  --out DIR    writes cameras.csv and cameras.png there (default out/bench)\n"
      "  --json FILE  rows and marginal_fraction as JSON\n"
      "  --quick      1280x720 only, 30 frames, 2 repetitions: about 10 s here\n"
      "  --main S     main view sizes instead of 1280x720,1920x1080 (e.g. 1920x1080)\n"
      "  --camera S   camera window sizes instead of 128x72 to 512x288 (e.g. 384x216)\n"
      "  --serial-passes  finishes each pass before the next, so that each pass's time\n"
      "               includes its rasterisation (where a frame goes; frames take longer)\n"
      "  --assets DIR models folder (default assets/models; 'none' draws boxes)\n"
      "  --dust MODE  off (default: the simulation's own dust only), on (about 150 sprites)\n"
      "               or dense (about 600): synthetic dust around and behind the vehicle\n"
      "               along its recent path, deterministic, ADDED to whatever dust the\n"
      "               simulation's snapshots already carry; none drops all dust (as before\n"
      "               the renderer drew any)\n"
      "  --vegetation on (default: the training yard's ground, grassland with grass, bushes,\n"
      "               trees and rocks around a gravel yard) or off (bare ground, one colour)\n"
      "  --link MODE  adds rows at 1280x720 with 256x144 cameras whose feeds cross a radio\n"
      "               link: digital (motion JPEG, 4 Mbit/s), analogue (a half-strength\n"
      "               signal's noise), single (digital, one feed) or all three; the rows\n"
      "               give the encode and decode time per frame and camera\n"
      "  --station N  adds two rows at 1280x720 with 256x144 cameras and the third-person\n"
      "               view, publishing to an instructor's station as a run does: with no\n"
      "               client and with N clients watching as its page does, side by side\n");
}

// ---- synthetic dust: the simulation may not emit any yet ----

struct PathPoint {
  double time;
  Vec3 position;
};

// Where the chassis was at `time` (linear between samples, clamped to the recorded span).
Vec3 pathAt(const std::vector<PathPoint>& path, double time) {
  if (time <= path.front().time) return path.front().position;
  if (time >= path.back().time) return path.back().position;
  const auto it = std::lower_bound(path.begin(), path.end(), time,
                                   [](const PathPoint& p, double t) { return p.time < t; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double u = (time - a.time) / std::max(1e-9, b.time - a.time);
  return a.position + u * (b.position - a.position);
}

// `count` sprites of up to 3 s of age: young ones small, dense and low behind the tracks, old
// ones large, faint and drifting. Sprite k keeps its age, offsets and size in every frame, so
// the cloud moves with the vehicle as a real one would, and the same seed gives the same dust.
void addSyntheticDust(SimSnapshot& snap, const std::vector<PathPoint>& path, int count,
                      uint64_t seed) {
  constexpr double kMaxAge = 3.0, kGauge = 0.55;
  for (int k = 0; k < count; ++k) {
    SplitMix64 rng(seed ^ (uint64_t(k) * 0xd1b54a32d192ed03ull));
    const double age = kMaxAge * rng.uniform();
    const double side = rng.uniform() < 0.5 ? -0.5 : 0.5;
    const Vec3 on_path = pathAt(path, snap.time - age - 0.1);
    const double spread = 0.2 + 0.6 * age;
    const double angle = 2 * M_PI * rng.uniform();
    const double r = spread * std::sqrt(rng.uniform());
    DustSnapshot d;
    d.position = on_path + snap.vehicle.chassis.orientation * Vec3(0, side * kGauge, 0) +
                 Vec3(r * std::cos(angle), r * std::sin(angle), 0.25 + 0.35 * age);
    d.radius = 0.6 + 0.9 * (age / kMaxAge);         // 0.6 .. 1.5 m
    d.opacity = 0.3 - 0.15 * (age / kMaxAge);       // 0.3 .. 0.15
    const double tint = 0.9 + 0.2 * rng.uniform();  // a little variation in the dust colour
    d.colour = tint * Vec3(0.55, 0.48, 0.38);
    snap.dust.push_back(d);
  }
}

}  // namespace

int runCamerasBench(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (flags.has("help")) return usage(), 0;
  if (!flags.check({"frames", "warmup", "reps", "block", "out", "json", "quick", "assets", "dust",
                    "vegetation", "link", "station", "main", "camera", "serial-passes", "help"}))
    return usage(), 2;
  const bool quick = flags.has("quick");
  const int frames = std::max(1, int(flags.number("frames", quick ? 30 : 40)));
  const double warmup = flags.number("warmup", quick ? 2 : 5);
  const int reps = std::max(1, int(flags.number("reps", quick ? 2 : 3)));
  const int block = std::max(1, int(flags.number("block", 5)));
  const std::string out_dir = flags.text("out", "out/bench");
  std::string assets = flags.text("assets", std::string(RCVSIM_SOURCE_DIR) + "/assets/models");
  if (assets == "none") assets.clear();
  const std::string dust = flags.text("dust", "off");
  if (dust != "none" && dust != "off" && dust != "on" && dust != "dense") return usage(), 2;
  const int dust_sprites = dust == "dense" ? 600 : dust == "on" ? 150 : 0;
  const std::string vegetation = flags.text("vegetation", "on");
  if (vegetation != "on" && vegetation != "off") return usage(), 2;
  const std::optional<std::vector<Size>> mains =
      sizesOf(flags.text("main", quick ? "1280x720" : "1280x720,1920x1080"));
  const std::optional<std::vector<Size>> cameras =
      sizesOf(flags.text("camera", "128x72,256x144,384x216,512x288"));
  if (!mains || !cameras) return usage(), 2;
  const std::string link_mode = flags.text("link", "off");
  std::vector<std::string> links;
  if (link_mode == "all")
    links = {"digital", "analogue", "single"};
  else if (link_mode == "digital" || link_mode == "analogue" || link_mode == "single")
    links = {link_mode};
  else if (link_mode != "off")
    return usage(), 2;

  const auto t_start = std::chrono::steady_clock::now();
  auto context = createHeadlessContext();
  if (!context) return std::fprintf(stderr, "%s", context.describeErrors().c_str()), 1;
  SimulationDef def;
  def.world = defaultWorld();
  // as in the paper: three breakable objects dropped from the sky at the start, breaking on the
  // ground near the autopilot's loop, so the views see fragments as well as static objects
  for (int i = 0; i < 3; ++i) {
    PropDef crate;
    crate.name = "dropped_" + std::to_string(i);
    crate.kind = PropKind::Crate;
    crate.pose.position = Vec3(4.0 + 4.0 * i, -3.0 - 3.0 * i, 12.0 + 2.0 * i);
    crate.mass_kg = 60;
    crate.breakable = Breakable{Material::Wood, 1500.0};
    def.props.push_back(crate);
  }
  if (vegetation == "on") {
    // the training yard's ground: grassland with its natural plants around a gravel yard
    SurfaceLayer yard = defaultSurfaceLayer(GroundKind::Gravel);
    yard.plants = {3, 0, 0, 0};
    yard.zone = Zone{0, 0, 33};
    def.surfaces = {defaultSurfaceLayer(GroundKind::Grass), yard};
  }
  auto sim = Simulation::create(def);
  if (!sim) return std::fprintf(stderr, "%s", sim.describeErrors().c_str()), 1;
  Simulation& s = *sim.value();

  // renderers first, so the start-up time covers context, shaders and the first frame
  std::vector<std::unique_ptr<Renderer>> renderers;
  std::vector<Config> configs;
  double startup_ms = 0;
  for (const Size& m : *mains)
    for (const Size& c : *cameras) {
      RendererSettings rs;
      rs.width = m.w, rs.height = m.h, rs.camera_width = c.w, rs.camera_height = c.h;
      rs.assets_dir = assets;
      rs.serial_pass_timing = flags.has("serial-passes");
      auto r = Renderer::create(*context.value(), rs, s.terrain(), def.vehicle,
                                {s.model(), def.surfaces, s.plants(), def.wind});
      if (!r) return std::fprintf(stderr, "%s", r.describeErrors().c_str()), 1;
      if (renderers.empty()) {
        r.value()->render(s.snapshot(), HudState{});
        r.value()->finish();
        startup_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start)
                .count();
      }
      renderers.push_back(std::move(r.value()));
      for (const char* setup : kSetups)
        configs.push_back({m, c, setup, renderers.back().get(), 0, {}, "off", {}, {}, -1, {}});
    }
  // a config of its own renderer at 1280x720 with 256x144 cameras (a link keeps its state in
  // its renderer); null when the renderer could not be made
  auto ownRenderer = [&](const char* setup) -> Config* {
    RendererSettings rs;
    rs.width = 1280, rs.height = 720, rs.camera_width = 256, rs.camera_height = 144;
    rs.assets_dir = assets;
    rs.serial_pass_timing = flags.has("serial-passes");
    auto r = Renderer::create(*context.value(), rs, s.terrain(), def.vehicle,
                              {s.model(), def.surfaces, s.plants(), def.wind});
    if (!r) return std::fprintf(stderr, "%s", r.describeErrors().c_str()), nullptr;
    renderers.push_back(std::move(r.value()));
    configs.push_back(
        {{1280, 720}, {256, 144}, setup, renderers.back().get(), 0, {}, "off", {}, {}, -1, {}});
    return &configs.back();
  };
  // the linked rows: one renderer per link and setup
  for (const std::string& mode : links)
    for (const char* setup : kSetups) {
      Config* c = ownRenderer(setup);
      if (!c) return 1;
      c->link = mode;
    }

  // the station rows: the same frame with a run's publishing, watched by none and by N
  const int watchers = int(flags.number("station", 0));
  std::unique_ptr<StationServer> station;
  std::unique_ptr<StationWatchers> clients;
  PublishCadence cadence;
  if (watchers > 0) {
    StationSettings ss;
    ss.port = 0;
    ss.page_dir = std::string(RCVSIM_SOURCE_DIR) + "/assets/station";
    Result<std::unique_ptr<StationServer>> started = StationServer::start(ss);
    if (!started) return std::fprintf(stderr, "%s", started.describeErrors().c_str()), 1;
    station = std::move(started).value();
    for (int n : {0, watchers}) {
      Config* c = ownRenderer("5+third");
      if (!c) return 1;
      c->watchers = n;
    }
    // the page's two pictures: the trainee's view and the cameras side by side
    clients = std::make_unique<StationWatchers>(station->port(), watchers,
                                                std::vector<std::string>{"main", "cameras"});
  }
  // what a run with a station does after its frame: the state, and the pictures while watched
  // (the row without clients reads nothing back, though the last watcher's interest lingers)
  auto publish = [&](const Config& c, const SimSnapshot& snap) {
    const auto now = std::chrono::steady_clock::now();
    Renderer& renderer = *c.renderer;
    if (cadence.picturesDue(now, c.watchers > 0 && station->feedsWatched()))
      publishFeedPictures(*station, renderer, def.vehicle.cameras.size());
    if (!cadence.stateDue(now)) return;
    std::string state = "{\"time_s\":" + std::to_string(snap.time) + ",\"bodies\":[";
    for (const BodySnapshot& b : snap.bodies)
      state += "[" + std::to_string(b.pose.position.x()) + "," +
               std::to_string(b.pose.position.y()) + "],";
    station->publishState(state + "[]]}");
  };

  FlipFlopAutopilot driver;
  std::vector<PathPoint> path;  // the chassis track for the synthetic dust
  auto step = [&] {
    s.step(driver.next(s.time()));
    if (dust_sprites > 0) path.push_back({s.time(), s.vehicle().chassisPose().position});
  };
  while (s.time() < warmup) step();
  std::vector<SimSnapshot> snapshots;  // 30 Hz, as a operator would see them
  const int steps_per_frame = std::max(1, int(std::lround(def.step_hz / 30.0)));
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < steps_per_frame; ++i) step();
    snapshots.push_back(s.snapshot());
  }
  size_t sim_dust = 0, all_dust = 0;
  for (SimSnapshot& snap : snapshots) {
    sim_dust += snap.dust.size();
    if (dust == "none") snap.dust.clear();
    if (dust_sprites > 0) addSyntheticDust(snap, path, dust_sprites, 0x5eed0d57u);
    all_dust += snap.dust.size();
  }
  std::printf("dust %s: %.0f sprites per frame (%.0f from the simulation)\n", dust.c_str(),
              double(all_dust) / double(snapshots.size()),
              double(sim_dust) / double(snapshots.size()));

  auto hudFor = [&](const Config& c) {
    HudState hud;
    hud.slot_mask = setupSlotMask(c.setup, int(def.vehicle.cameras.size()));
    return hud;
  };
  // the snapshots as a config's renderer gets them: with its link, and each repetition later
  // than the last, so a link's clock only runs forwards
  const double span_s = snapshots.back().time - snapshots.front().time + 1.0;
  auto shown = [&](const Config& c, size_t frame, int repetition) {
    SimSnapshot snap = snapshots[frame];
    snap.link = linkFor(c.link);
    snap.time += repetition * span_s;
    return snap;
  };
  std::vector<std::vector<FeedStats>> codec(configs.size());
  for (Config& c : configs) {  // untimed: llvmpipe compiles its shader variants lazily
    for (int i = 0; i < 3; ++i) c.passes = c.renderer->render(shown(c, 0, 0), hudFor(c)).passes;
    c.ms.resize(reps);
  }
  for (int r = 0; r < reps; ++r) {
    for (int first = 0; first < frames; first += block) {
      for (size_t k = 0; k < configs.size(); ++k) {
        Config& c = configs[(k + size_t(r) * 7) % configs.size()];  // rotate the order per rep
        const HudState hud = hudFor(c);
        if (clients) clients->watch(c.watchers > 0);
        for (int f = first; f < std::min(frames, first + block); ++f) {
          const SimSnapshot snap = shown(c, size_t(f), r);
          const auto t0 = std::chrono::steady_clock::now();
          // a link renders only the cameras that are due: the most passes of a frame
          const FrameStats frame = c.renderer->render(snap, hud);
          c.passes = std::max(c.passes, frame.passes);
          c.samplePasses(frame.pass_times);
          c.renderer->finish();
          if (c.watchers >= 0) publish(c, snap);
          c.ms[r].push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                  .count());
          sampleCodec(c, hud.active_view, codec[size_t(&c - configs.data())]);
        }
      }
    }
    if (clients) clients->watch(false);
    std::printf("repetition %d of %d done\n", r + 1, reps);
    std::fflush(stdout);
  }

  std::filesystem::create_directories(out_dir);
  std::ostringstream csv;
  csv << "main,setup,camera,link,station_clients,repetition,median_ms,p90_ms,passes,"
         "main_encode_ms,main_decode_ms,camera_encode_ms,camera_decode_ms\n";
  std::vector<double> medians, p90s;
  for (const Config& c : configs) {
    std::vector<double> all;
    for (int r = 0; r < reps; ++r) {
      csv << c.main.text() << ',' << c.setup << ',' << c.camera.text() << ',' << c.link << ','
          << c.watchers << ',' << r << ',' << median(c.ms[r]) << ',' << percentile(c.ms[r], 0.9)
          << ',' << c.passes << ',' << ',' << median(c.encode_ms[0]) << ','
          << median(c.decode_ms[0]) << ',' << median(c.encode_ms[1]) << ','
          << median(c.decode_ms[1]) << '\n';
      all.insert(all.end(), c.ms[r].begin(), c.ms[r].end());
    }
    medians.push_back(median(all));
    p90s.push_back(percentile(all, 0.9));
  }
  if (!writeOutput(out_dir + "/cameras.csv", csv.str())) return 1;

  // marginal cost of a camera: least-squares slope of median time over passes
  std::printf("\nmarginal cost per added camera (slope over setups 1/3/5/5+third):\n");
  std::printf("%-10s %-8s %10s %10s %10s %10s %10s\n", "main", "camera", "main_ms", "1->3", "3->5",
              "5->+third", "fit");
  double marginal_fraction = std::nan("");
  for (size_t i = 0; i + 3 < configs.size(); i += 4) {
    const double m1 = medians[i];
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < 4; ++k) {
      const double x = configs[i + k].passes, y = medians[i + k];
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double slope = (4 * sxy - sx * sy) / std::max(1e-9, 4 * sxx - sx * sx);
    const double steps[3] = {(medians[i + 1] - m1) / 2, (medians[i + 2] - medians[i + 1]) / 2,
                             medians[i + 3] - medians[i + 2]};
    std::printf(
        "%-10s %-8s %10.2f",
        (configs[i].main.text() + (configs[i].link == "off" ? "" : " " + configs[i].link)).c_str(),
        configs[i].camera.text().c_str(), m1);
    for (double d : steps) std::printf(" %4.2f(%3.0f%%)", d, 100 * d / m1);
    std::printf(" %4.2f(%3.0f%%)\n", slope, 100 * slope / m1);
    if (configs[i].main.w == 1280 && configs[i].camera.w == 256 && configs[i].link == "off")
      marginal_fraction = slope / m1;
  }

  std::printf("\n%-10s %-8s %-8s %-9s %8s %10s %8s %8s %8s %8s %8s\n", "main", "setup", "camera",
              "link", "passes", "median_ms", "p90_ms", "main_enc", "main_dec", "cam_enc",
              "cam_dec");
  for (size_t i = 0; i < configs.size(); ++i) {
    const Config& c = configs[i];
    const bool linked = c.link != "off";
    const std::string link = c.watchers >= 0 ? "station" + std::to_string(c.watchers) : c.link;
    std::printf("%-10s %-8s %-8s %-9s %8d %10.2f %8.2f", c.main.text().c_str(), c.setup.c_str(),
                c.camera.text().c_str(), link.c_str(), c.passes, medians[i], p90s[i]);
    if (linked)
      std::printf(" %8.3f %8.3f %8.3f %8.3f", median(c.encode_ms[0]), median(c.decode_ms[0]),
                  median(c.encode_ms[1]), median(c.decode_ms[1]));
    std::printf("\n");
  }
  std::printf("\nmedian time per pass, CPU/GPU ms (GPU: the driver's timer queries, '-' none):\n");
  for (const Config& c : configs) {
    std::printf("%-10s %-8s %-8s %-9s", c.main.text().c_str(), c.setup.c_str(),
                c.camera.text().c_str(), c.watchers >= 0 ? "station" : c.link.c_str());
    for (const Config::PassSamples& p : c.passes_ms) {
      if (p.gpu_ms.empty())
        std::printf("  %s %.2f/-", p.name.c_str(), median(p.cpu_ms));
      else
        std::printf("  %s %.2f/%.2f", p.name.c_str(), median(p.cpu_ms), median(p.gpu_ms));
    }
    std::printf("\n");
  }
  std::printf("\nstart to first frame: %.0f ms; %d frames x %d reps per configuration\n",
              startup_ms, frames, reps);
  if (clients) {
    const double none = medians[configs.size() - 2], watched = medians.back();
    std::printf(
        "station: %d clients watching cost %+.2f ms a frame (%+.1f %%), %llu pictures "
        "sent\n",
        watchers, watched - none, 100 * (watched - none) / none,
        static_cast<unsigned long long>(clients->pictures()));
  }

  const Status png = writePng(out_dir + "/cameras.png", plot(configs, *mains, *cameras, medians));
  if (!png) std::fprintf(stderr, "%s", png.describeErrors().c_str());
  if (flags.has("json")) {
    std::ostringstream json;
    json << "{\n  \"frames\": " << frames << ",\n  \"repetitions\": " << reps << ",\n  \"dust\": \""
         << dust << "\",\n  \"vegetation\": \"" << vegetation
         << "\",\n  \"plants\": " << s.plants().size() << ",\n  \"startup_ms\": " << startup_ms
         << ",\n  \"marginal_fraction\": "
         << (std::isnan(marginal_fraction) ? std::string("null")
                                           : std::to_string(marginal_fraction))
         << ",\n  \"rows\": [\n";
    for (size_t i = 0; i < configs.size(); ++i)
      json << "    {\"main\": \"" << configs[i].main.text() << "\", \"setup\": \""
           << configs[i].setup << "\", \"camera\": \"" << configs[i].camera.text()
           << "\", \"link\": \"" << configs[i].link
           << "\", \"station_clients\": " << configs[i].watchers
           << ", \"median_ms\": " << medians[i] << ", \"p90_ms\": " << p90s[i]
           << ", \"passes\": " << configs[i].passes
           << ", \"main_encode_ms\": " << median(configs[i].encode_ms[0])
           << ", \"main_decode_ms\": " << median(configs[i].decode_ms[0])
           << ", \"camera_encode_ms\": " << median(configs[i].encode_ms[1])
           << ", \"camera_decode_ms\": " << median(configs[i].decode_ms[1])
           << ", \"passes_ms\": " << passesJson(configs[i]) << "}"
           << (i + 1 < configs.size() ? ",\n" : "\n");
    json << "  ]\n}\n";
    if (!writeOutput(flags.text("json"), json.str())) return 1;
  }
  return csv && png ? 0 : 1;
}

}  // namespace rcvsim::bench
