// PlaybackBar: the transport of the animation, bound to the model's PlaybackClock: back to the
// start (Home), play/pause (Ctrl+Space), single steps back and forward, a time scrubber over the
// run, the speed (0.1× to 10×, real time by default) and the time shown.
#pragma once

#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;
class QSlider;

namespace stickslip::ui {

class PlaybackClock;

class PlaybackBar : public QToolBar {
    Q_OBJECT
public:
    // The scrubber's resolution: this many positions over the run.
    static constexpr int scrubberSteps = 2000;

    PlaybackBar(PlaybackClock* clock, QWidget* parent = nullptr);

    QAction* goToStartAction() const { return start_; }
    QAction* playAction() const { return play_; }
    QAction* stepBackAction() const { return back_; }
    QAction* stepForwardAction() const { return forward_; }
    QSlider* scrubber() const { return scrubber_; }
    QComboBox* speedBox() const { return speed_; }

    // The speeds offered (the clock accepts any in its range).
    static QList<double> speeds();

private:
    void showTime(double t);
    void showPlaying(bool playing);
    void showSpeed(double speed);

    PlaybackClock* clock_;
    QAction* start_ = nullptr;
    QAction* play_ = nullptr;
    QAction* back_ = nullptr;
    QAction* forward_ = nullptr;
    QSlider* scrubber_ = nullptr;
    QComboBox* speed_ = nullptr;
    QLabel* time_ = nullptr;
    bool updating_ = false;
};

}  // namespace stickslip::ui
