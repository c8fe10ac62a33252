// AnalysisPanel: the numbers beside the plots. The linear analysis of the frictionless loop
// (eigenvalues of eq. 2, with and without viscous b, the Routh–Hurwitz verdict), the equilibrium
// sets x_L, x_H (eq. 8) and y_L, y_H (eq. 9), the set-U verdict (eq. 11), the stop reason of the
// last run and the iteration map's fixed points (with the paper's values for a paper preset).
// Above them the answers: the limit-cycle report of the initial state (core limitCycle: settles,
// limit cycle, unstable or undecided, with the cycle's figures), "real or the band's?" in words
// (core bandOrigin) and, with a pinned reference, the differences "now vs reference (Δ)".
#pragma once

#include "ui/scene/scene.h"

#include <QElapsedTimer>
#include <QWidget>

class QTextBrowser;

class QTimer;

namespace stickslip::ui {

class AnalysisPanel : public QWidget {
    Q_OBJECT
public:
    explicit AnalysisPanel(QWidget* parent = nullptr);

    // While scenes come faster than this (a slider dragged), the document is laid out at most
    // once per interval, for the newest scene: numbers changing 40 times a second cannot be read,
    // and each layout and paint of the document takes the GUI thread from the plots.
    static constexpr int minRebuildIntervalMs = 100;

    // The document is laid out for the new scene after the paints already waiting (the plots' of
    // the same scene come first; text() and html() lay it out at once when asked before), and at
    // most once per minRebuildIntervalMs.
    void setScene(const ScenePtr& scene);
    // The scene and the compute time it took, laid out once (setScene then setComputeTime would
    // lay the document out twice).
    void setScene(const ScenePtr& scene, double computeMilliseconds);
    void setComputeTime(double milliseconds);
    // The whole text shown, as plain text (tests, clipboard).
    QString text() const;
    QString html() const;  // the document shown
    ScenePtr scene() const { return scene_; }
    // The report's attractors whatever the start (CycleReport::attractors): each with its basin,
    // the basin boundaries, "multistable" said plainly; empty without them.
    static QString attractorsHtml(const CycleReport& report);
    // How many times a scene's document was laid out (tests).
    int rebuildCount() const { return rebuilds_; }

protected:
    void changeEvent(QEvent* event) override;
    bool event(QEvent* event) override;

private:
    void applyPalette();
    void rebuild();
    void rebuildRun();  // the "Last run" section (also on a new compute time)
    void rebuildMap();
    void rebuildCycle();    // the limit-cycle report, its origin and the comparison
    void publish();     // the sections into the one document, when it changed

    void flushPending() const;  // the posted rebuild, now

    ScenePtr scene_;
    mutable bool rebuildPending_ = false;
    mutable QElapsedTimer sinceRebuild_;  // since the last layout of a scene's document
    QTimer* deferred_ = nullptr;           // the rebuild deferred to the end of the interval
    mutable int rebuilds_ = 0;
    double computeMs_ = -1.0;
    QString linear_, geometry_, run_, map_;  // the sections' HTML
    QString cycle_, origin_, compare_;       // empty sections are left out
    QString published_;
    QTextBrowser* view_ = nullptr;
};

// Readable forms used by the panel (and its tests).
QString formatEigenvalue(const std::complex<double>& lambda);
QString formatNumber(double value, int significant = 3);

}  // namespace stickslip::ui
