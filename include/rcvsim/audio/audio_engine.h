// Sound of the simulation: engine and track loops that follow the vehicle, and one-shot cues
// for events. The only module that talks to OpenAL; its types stay out of this header.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/event.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/snapshot.h"

namespace rcvsim {

/// Where the mixed sound goes.
enum class AudioOutput {
  Device,    ///< the default playback device; create() fails where there is none
  Loopback,  ///< rendered on request (tests, recording a headless run to a WAV)
};

/// Everything create() needs; defaults suit the MV-3's diesel.
struct AudioSettings {
  AudioOutput output = AudioOutput::Device;  ///< device or loopback
  std::string sounds_dir;     ///< folder holding the WAVs rcvsim-soundgen writes (assets/sounds)
  int loopback_rate = 44100;  ///< loopback sample rate (Hz); the device picks its own
  double volume = 1.0;        ///< master volume 0..1
  bool muted = false;         ///< start muted
  double engine_gain = 1.0;   ///< engine loop level in the mix, so it can be balanced or soloed
  double tracks_gain = 1.0;   ///< track rumble level in the mix
  double cues_gain = 1.0;     ///< event cue level in the mix
  double idle_rpm = 800.0;    ///< engine speed at zero throttle; the recorded loop's pitch
  double max_rpm = 2200.0;    ///< engine speed at full throttle
  double rpm_time_constant = 0.6;  ///< first-order lag (s): engines spin up and down, not jump
};

/// One-shot sounds the engine can play.
enum class Cue {
  Impact,         ///< a collision
  BreakGlass,     ///< glass broke
  BreakWood,      ///< wood broke
  BreakBrick,     ///< brick broke
  BreakConcrete,  ///< concrete broke
  RopeTaut,       ///< the tow rope took up the load
  Attach,         ///< the rope or gripper attached
  Release,        ///< the rope or gripper let go
  GearShift,      ///< the operator changed gear
};

/// The cue an event sounds like, or none; a break sounds as its material.
std::optional<Cue> cueForEvent(const Event& event);

/// The break cue of a material.
Cue cueForMaterial(Material material);

/// Owns an OpenAL device and context and the sources placed at the vehicle.
class AudioEngine {
 public:
  /// Loads every WAV from settings.sounds_dir and opens the output; an error (naming a bad
  /// file, or saying there is no device) lets the app warn once and carry on silently.
  static Result<std::unique_ptr<AudioEngine>> create(const AudioSettings& settings);
  /// Stops every sound and closes the device.
  ~AudioEngine();
  /// Not copyable: it owns the device.
  AudioEngine(const AudioEngine&) = delete;
  /// Not copyable: it owns the device.
  AudioEngine& operator=(const AudioEngine&) = delete;

  /// Advances the engine-speed model by `dt` s, moves the loops to the vehicle and the
  /// listener to `listener` (the active camera), and plays a cue for each of `events` (those
  /// of the steps since the last update).
  void update(const SimSnapshot& snapshot, std::span<const Event> events, const Pose& listener,
              double dt);
  /// Plays `cue` once at `position`; update() calls it for events.
  void playCue(Cue cue, const Vec3& position);

  /// Sets the master volume, clamped to 0..1.
  void setVolume(double volume);
  /// Master volume 0..1.
  double volume() const;
  /// Silences or restores all output without losing the volume.
  void setMuted(bool muted);
  /// True while muted.
  bool muted() const;
  /// Toggles mute when `buttons` (a frame's ControlButton bits) holds kButtonMute.
  void handleButtons(uint32_t buttons);

  /// Modelled engine speed (rpm), for the HUD and tests.
  double engineRpm() const;
  /// Output sample rate (Hz).
  int sampleRate() const;
  /// Renders the next `frames` mono samples in loopback mode (empty in device mode, where
  /// the device pulls samples itself).
  std::vector<int16_t> renderLoopback(int frames);
  /// renderLoopback() for `seconds` of sound, carrying the fraction of a frame to the next
  /// call, so one call per simulation frame keeps a recording in step with simulated time.
  std::vector<int16_t> renderLoopbackFor(double seconds);

 private:
  struct Impl;
  explicit AudioEngine(std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
