// Animation export: frames of one view, or of several side by side ("mechanism+phase-xv"), at
// the times of a playback, written as an animated GIF (giflib) or as a numbered PNG sequence.
// Every frame is drawn by the views' one paint entry (View::paint) with the playhead set, on a
// scene already computed: exporting costs painting, never computing.
//
// Contract
// - Frame k shows run time start + k · speed / fps; there are round(duration · fps) frames
//   (at least 1). The default duration is the rest of the run at that speed, at most
//   defaultMaxDuration seconds.
// - GIF: one global palette for all frames (animationPalette(): the style colours with their
//   antialiasing tints, greys and a colour cube), so that a line keeps its colour from frame to
//   frame; each frame after the first stores only the rectangle that changed; the delays add up
//   to the frame times (centiseconds, the GIF unit); it loops forever.
// - A target ending in .gif (any case) is a GIF; a target that is an empty folder, or a name
//   without a suffix, is a folder of frame-0001.png, frame-0002.png, ...
// - Nothing partial is left behind: the GIF is streamed through the one all-or-nothing writer
//   (ui/persist/file_writer.h), the frames are written into a temporary folder beside the target
//   that is renamed at the end, every write checked. Failure, cancellation or SIGINT / SIGTERM
//   leaves the target as it was and no temporary file or folder; failure and cancellation return
//   false with *error set to one sentence naming the file and the reason.
#pragma once

#include "ui/output/export.h"

#include <QRgb>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>

#include <functional>
#include <limits>
#include <vector>

namespace stickslip::ui {

class View;
struct Scene;

struct AnimationSettings {
    static constexpr int maxFps = 50;              // the GIF's finest delay is 2 cs
    static constexpr int maxFrames = 3000;
    static constexpr double defaultMaxDuration = 30.0;  // s of animation
    int fps = 15;            // frames per second of the animation, 1..maxFps
    double speed = 1.0;      // run seconds per animation second, 0.1..10 (PlaybackClock's range)
    double duration = std::numeric_limits<double>::quiet_NaN();  // s of animation; NaN: default
    double start = std::numeric_limits<double>::quiet_NaN();     // run time of frame 0; NaN: run start
    QSize size = QSize(960, 540);
    int dpi = defaultExportDpi;
};

// One sentence when the settings cannot make an animation (fps, speed, duration, size), else empty.
QString checkAnimationSettings(const AnimationSettings& settings);

enum class AnimationFormat { Gif, PngFrames, Invalid };
// What a target names (see the contract); Invalid with *error set for anything else.
AnimationFormat animationFormat(const QString& target, QString* error);
// Whether the target can be written (its folder exists and is writable; a frame folder does not
// exist yet or is empty). One sentence in *error when not.
bool checkAnimationTarget(const QString& target, QString* error);

// "mechanism+phase-xv" → {"mechanism", "phase-xv"}; empty with *error naming the unknown view.
QStringList animationViewNames(const QString& spec, QString* error);

// The run times of the frames for `scene`'s main trajectory.
std::vector<double> animationFrameTimes(const Scene& scene, const AnimationSettings& settings);

// The views side by side in equal columns of the target (one view: the whole target).
PaintFunction sideBySide(const std::vector<const View*>& views);

// The palette every GIF frame uses (256 colours).
QVector<QRgb> animationPalette();

// Called after each frame with (frames done, frames in all); returning false cancels.
using AnimationProgress = std::function<bool(int done, int total)>;

// Sets each view's playhead to each frame's time, renders the views side by side and writes
// the frames to `target`. The views must show `scene` already. *cancelled (when given) tells a
// cancellation from a failure.
bool exportAnimation(const std::vector<View*>& views, const Scene& scene, const AnimationSettings& settings,
                     const QString& target, QString* error, const AnimationProgress& progress = {},
                     bool* cancelled = nullptr);

}  // namespace stickslip::ui
