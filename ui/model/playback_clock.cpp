#include "ui/model/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

PlaybackClock::PlaybackClock(QObject* parent) : QObject(parent) {
    timer_.setInterval(int(std::lround(1000.0 / framesPerSecond)));
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &PlaybackClock::tick);
}

void PlaybackClock::setSpan(double start, double end) {
    if (!std::isfinite(start) || !std::isfinite(end)) return;
    if (end < start) std::swap(start, end);
    if (start == start_ && end == end_) return;
    start_ = start;
    end_ = end;
    emit spanChanged(start_, end_);
    const double t = std::clamp(t_, start_, end_);
    if (t != t_) {
        t_ = t;
        emit timeChanged(t_);
    }
}

bool PlaybackClock::setTime(double t) {
    if (std::isnan(t)) return false;
    t = std::clamp(t, start_, end_);
    if (t != t_) {
        t_ = t;
        emit timeChanged(t_);
    }
    return true;
}

double PlaybackClock::setSpeed(double speed) {
    if (std::isnan(speed)) return speed_;
    speed = std::clamp(speed, minSpeed, maxSpeed);
    if (speed != speed_) {
        speed_ = speed;
        emit speedChanged(speed_);
    }
    return speed_;
}

void PlaybackClock::setPlaying(bool playing) {
    if (playing == playing_) return;
    playing_ = playing;
    if (playing_) {
        wall_.start();
        timer_.start();
    } else {
        timer_.stop();
    }
    emit playingChanged(playing_);
}

void PlaybackClock::play() {
    if (t_ >= end_) setTime(start_);
    if (end_ > start_) setPlaying(true);
}

void PlaybackClock::pause() { setPlaying(false); }

void PlaybackClock::togglePlaying() {
    if (playing_) pause();
    else play();
}

void PlaybackClock::stepForward() {
    pause();
    setTime(t_ + stepLength());
}

void PlaybackClock::stepBackward() {
    pause();
    setTime(t_ - stepLength());
}

void PlaybackClock::advance(double wallSeconds) {
    if (!playing_ || !(wallSeconds > 0.0)) return;
    setTime(t_ + speed_ * wallSeconds);
    if (t_ >= end_) setPlaying(false);
}

void PlaybackClock::tick() {
    // The wall time since the last tick, so that a slow paint does not slow the clock.
    const double seconds = wall_.nsecsElapsed() * 1e-9;
    wall_.restart();
    advance(std::min(seconds, 0.25));
}

}  // namespace stickslip::ui
