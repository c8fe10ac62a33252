// PlaybackClock: the one clock of the animation, held by the ExplorerModel. It runs over the
// current scene's time span [start, end] (the main trajectory's), in real time by default:
// speed 1 is one second of the run per second of wall time, from minSpeed to maxSpeed. Every view
// draws its marker at time() (View::setPlayhead); playing costs painting, never computing.
//
// - play() from the end starts over; reaching the end pauses there.
// - stepForward()/stepBackward() move by one frame of playback at the current speed,
//   speed / framesPerSecond seconds of the run, and pause.
// - advance(wallSeconds) is what the timer calls while playing (and the tests call directly).
// - A new span (setSpan) keeps the time where it was when it still lies inside.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace stickslip::ui {

class PlaybackClock : public QObject {
    Q_OBJECT
public:
    static constexpr double minSpeed = 0.1;
    static constexpr double maxSpeed = 10.0;
    static constexpr double framesPerSecond = 30.0;  // the timer's rate and one step's length

    explicit PlaybackClock(QObject* parent = nullptr);

    double time() const { return t_; }
    double start() const { return start_; }
    double end() const { return end_; }
    double speed() const { return speed_; }
    bool playing() const { return playing_; }
    // The run time one step moves: speed / framesPerSecond.
    double stepLength() const { return speed_ / framesPerSecond; }

    void setSpan(double start, double end);
    // Clamped to [start, end]; a NaN is refused (false).
    bool setTime(double t);
    // Clamped to [minSpeed, maxSpeed]; returns the speed set. A NaN is refused (speed unchanged).
    double setSpeed(double speed);
    void play();
    void pause();
    void togglePlaying();
    void stepForward();
    void stepBackward();
    // Advances by speed × wallSeconds (while playing; pauses at the end).
    void advance(double wallSeconds);

signals:
    void timeChanged(double t);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void spanChanged(double start, double end);

private:
    void tick();
    void setPlaying(bool playing);

    double start_ = 0.0, end_ = 0.0, t_ = 0.0;
    double speed_ = 1.0;
    bool playing_ = false;
    QTimer timer_;
    QElapsedTimer wall_;
};

}  // namespace stickslip::ui
