#include "ui/window/playback_bar.h"

#include "ui/model/playback_clock.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>

#include <cmath>

namespace stickslip::ui {

QList<double> PlaybackBar::speeds() { return {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0}; }

PlaybackBar::PlaybackBar(PlaybackClock* clock, QWidget* parent) : QToolBar(tr("Playback"), parent), clock_(clock) {
    setObjectName(QStringLiteral("playbackBar"));
    // Home: a plain key; a field that takes typed text keeps it (its cursor to the start), as
    // does a view that uses it (the 3-D view's default camera).
    start_ = addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Go to start"));
    start_->setObjectName(QStringLiteral("action_goToStart"));
    start_->setShortcut(QKeySequence(Qt::Key_Home));
    start_->setToolTip(tr("Back to the start of the run; playing goes on from there (Home)"));
    back_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekBackward), tr("Step back"));
    back_->setObjectName(QStringLiteral("action_stepBack"));
    back_->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Left));
    back_->setToolTip(tr("One frame back (Alt+Left)"));
    play_ = addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play"));
    play_->setObjectName(QStringLiteral("action_play"));
    play_->setCheckable(true);
    play_->setToolTip(tr("Play or pause the motion along the orbit (Ctrl+Space)"));
    play_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    forward_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), tr("Step forward"));
    forward_->setObjectName(QStringLiteral("action_stepForward"));
    forward_->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Right));
    forward_->setToolTip(tr("One frame forward (Alt+Right)"));

    scrubber_ = new QSlider(Qt::Horizontal, this);
    scrubber_->setObjectName(QStringLiteral("playbackScrubber"));
    scrubber_->setRange(0, scrubberSteps);
    scrubber_->setMinimumWidth(220);
    scrubber_->setToolTip(tr("Playback time: drag to move the marker along the orbit in every view"));
    addWidget(scrubber_);
    time_ = new QLabel(this);
    time_->setObjectName(QStringLiteral("playbackTime"));
    time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(QStringLiteral("t = 000.00 s  ")));
    addWidget(time_);
    speed_ = new QComboBox(this);
    speed_->setObjectName(QStringLiteral("playbackSpeed"));
    speed_->setToolTip(tr("Playback speed: run seconds per second (1\u00d7 is real time)"));
    for (double s : speeds()) speed_->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    addWidget(speed_);

    connect(play_, &QAction::triggered, clock_, [this](bool on) {
        if (on) clock_->play();
        else clock_->pause();
    });
    connect(start_, &QAction::triggered, clock_, [this] { clock_->setTime(clock_->start()); });
    connect(back_, &QAction::triggered, clock_, &PlaybackClock::stepBackward);
    connect(forward_, &QAction::triggered, clock_, &PlaybackClock::stepForward);
    connect(scrubber_, &QSlider::valueChanged, this, [this](int v) {
        if (updating_) return;
        clock_->setTime(clock_->start() + (clock_->end() - clock_->start()) * v / double(scrubberSteps));
    });
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this](int i) { clock_->setSpeed(speed_->itemData(i).toDouble()); });
    connect(clock_, &PlaybackClock::timeChanged, this, &PlaybackBar::showTime);
    connect(clock_, &PlaybackClock::spanChanged, this, [this] { showTime(clock_->time()); });
    connect(clock_, &PlaybackClock::playingChanged, this, &PlaybackBar::showPlaying);
    connect(clock_, &PlaybackClock::speedChanged, this, &PlaybackBar::showSpeed);
    showTime(clock_->time());
    showPlaying(clock_->playing());
    showSpeed(clock_->speed());
}

void PlaybackBar::showTime(double t) {
    const double span = clock_->end() - clock_->start();
    updating_ = true;
    scrubber_->setValue(span > 0 ? int(std::lround((t - clock_->start()) / span * scrubberSteps)) : 0);
    updating_ = false;
    time_->setText(QStringLiteral("t = %1 s").arg(QString::number(t, 'f', 2)));
}

void PlaybackBar::showPlaying(bool playing) {
    play_->setChecked(playing);
    play_->setText(playing ? tr("Pause") : tr("Play"));
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void PlaybackBar::showSpeed(double speed) {
    const QSignalBlocker block(speed_);
    int best = 0;
    for (int i = 0; i < speed_->count(); ++i)
        if (std::abs(speed_->itemData(i).toDouble() - speed) < std::abs(speed_->itemData(best).toDouble() - speed))
            best = i;
    speed_->setCurrentIndex(best);
}

}  // namespace stickslip::ui
