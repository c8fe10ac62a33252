// Themes (ui/style/theme.h), offscreen: every view rendered in each theme has the theme's background,
// text and axes that read on it (WCAG contrast >= 4.5), the colours of meaning against it (>= 3) and
// told apart from each other; the dark render is dark; the projector's pens and markers are
// thicker. The window follows a theme chosen in View ▸ Theme and remembers it. The mechanism figure
// fills its view at 16:9 and 4:3 without overlapping labels. With STICKSLIP_THEME_RENDERS=DIR the
// renders are written there to be looked at.
#include "tests/ui/classroom_tolerances.h"
#include "tests/views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
#include "ui/style/theme.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/model/undo.h"
#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"
#include "ui/views/frame/analysis_plot_view.h"
#include "ui/views/painted/mechanism_view.h"
#include "ui/window/analysis_controller.h"
#include "ui/views/frame/plot_view.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <qwt_text_label.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QPen>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <map>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
using T = stickslip::ui::testing::UiTolerances;

namespace {

const ThemeName allThemes[] = {ThemeName::Light, ThemeName::Dark, ThemeName::Projector};

// The current theme for the life of the object, light again afterwards.
struct ThemeScope {
    explicit ThemeScope(ThemeName t) { setCurrentTheme(t); }
    ~ThemeScope() { setCurrentTheme(ThemeName::Light); }
};

QColor mostFrequentColour(const QImage& image) {
    std::map<QRgb, int> counts;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) ++counts[image.pixel(x, y)];
    QRgb best = 0;
    int n = -1;
    for (const auto& [rgb, count] : counts)
        if (count > n) {
            n = count;
            best = rgb;
        }
    return QColor(best);
}

double meanLuminance(const QImage& image) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            sum += style::luminance(QColor(image.pixel(x, y)));
            ++n;
        }
    return n ? sum / n : 0.0;
}

// Pixels within `match` (Delta E) of `c`.
int pixelsNear(const QImage& image, const QColor& c, double match) {
    int n = 0;
    std::map<QRgb, bool> memo;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            auto it = memo.find(p);
            if (it == memo.end()) it = memo.emplace(p, style::colourDifference(QColor(p), c) <= match).first;
            if (it->second) ++n;
        }
    return n;
}

// Pixels that read on `background` as text must (contrast at least minTextContrast).
int readablePixels(const QImage& image, const QColor& background) {
    int n = 0;
    std::map<QRgb, bool> memo;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            auto it = memo.find(p);
            if (it == memo.end())
                it = memo.emplace(p, style::contrast(QColor(p), background) >= T::minTextContrast).first;
            if (it->second) ++n;
        }
    return n;
}

QwtPlotCurve* curveTitled(QwtPlot* plot, const QString& part) {
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text().contains(part)) return static_cast<QwtPlotCurve*>(item);
    return nullptr;
}

}  // namespace

class TstThemes : public QObject {
    Q_OBJECT
    ScenePtr pid_;

private slots:
    void initTestCase() {
        pid_ = testscenes::pidScene();
        QVERIFY(pid_ && pid_->main && pid_->main->size() > 10);
    }
    void cleanup() { setCurrentTheme(ThemeName::Light); }

    void keys() {
        QCOMPARE(themeKeys(), (QStringList{"light", "dark", "projector"}));
        for (ThemeName t : allThemes) QCOMPARE(themeFromKey(themeKey(t).toUpper()), std::optional<ThemeName>(t));
        QVERIFY(!themeFromKey(QStringLiteral("sepia")));
    }

    // The palette of each theme: text reads, the colours of meaning show and differ.
    void paletteContrast_data() {
        QTest::addColumn<int>("theme");
        for (ThemeName t : allThemes) QTest::newRow(qPrintable(themeKey(t))) << int(t);
    }
    void paletteContrast() {
        QFETCH(int, theme);
        const Theme& t = themeFor(ThemeName(theme));
        auto check = [&](const char* what, const QColor& c, double minimum) {
            const double k = style::contrast(c, t.background);
            QVERIFY2(k >= minimum, qPrintable(QStringLiteral("%1 %2 on %3: contrast %4, expected >= %5")
                                                  .arg(QLatin1String(what), c.name(), t.background.name())
                                                  .arg(k, 0, 'f', 2)
                                                  .arg(minimum)));
        };
        check("ink", t.ink, T::minTextContrast);
        check("subtle ink", t.subtleInk, T::minTextContrast);
        check("band ink", t.bandInk, T::minTextContrast);
        check("equilibrium set", t.equilibrium, T::minTextContrast);
        const char* names[] = {"stick", "slip+", "slip-"};
        for (int i = 0; i < 3; ++i) check(names[i], t.modes[std::size_t(i)], T::minModeContrast);
        check("friction force", t.frictionForce, T::minModeContrast);
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j) {
                const double d = style::colourDifference(t.modes[std::size_t(i)], t.modes[std::size_t(j)]);
                QVERIFY2(d >= T::minModeDifference,
                         qPrintable(QStringLiteral("%1 and %2: Delta E %3, expected >= %4")
                                        .arg(QLatin1String(names[i]), QLatin1String(names[j]))
                                        .arg(d, 0, 'f', 1)
                                        .arg(T::minModeDifference)));
            }
        // The same hue family in every theme: each mode's hue within 30 degrees of the light one.
        const Theme& light = themeFor(ThemeName::Light);
        for (int i = 0; i < 3; ++i) {
            const int h = t.modes[std::size_t(i)].hslHue(), h0 = light.modes[std::size_t(i)].hslHue();
            const int dh = std::min(std::abs(h - h0), 360 - std::abs(h - h0));
            QVERIFY2(dh <= 30, qPrintable(QStringLiteral("%1: hue %2 against %3 in the light theme")
                                              .arg(QLatin1String(names[i]))
                                              .arg(h)
                                              .arg(h0)));
        }
    }

    // Every view in every theme, rendered as an export renders it.
    void viewRenders_data() {
        QTest::addColumn<int>("theme");
        QTest::addColumn<QString>("view");
        for (ThemeName t : allThemes)
            for (const QString& name : viewNames())
                QTest::newRow(qPrintable(themeKey(t) + QLatin1Char('/') + name)) << int(t) << name;
    }
    void viewRenders() {
        QFETCH(int, theme);
        QFETCH(QString, view);
        ThemeScope scope{ThemeName(theme)};
        const Theme& t = currentTheme();
        std::unique_ptr<View> v(createView(view));
        QVERIFY(v);
        v->resize(T::renderSize);
        v->setScene(pid_);
        const QImage image = renderViewImage(*v, T::renderSize);
        QVERIFY(!image.isNull());
        if (qEnvironmentVariableIsSet("STICKSLIP_THEME_RENDERS"))
            image.save(QStringLiteral("%1/%2-%3.png")
                           .arg(qEnvironmentVariable("STICKSLIP_THEME_RENDERS"), themeKey(t.name), view));

        // The background is the theme's.
        const QColor bg = mostFrequentColour(image);
        QVERIFY2(style::colourDifference(bg, t.background) < 3.0,
                 qPrintable(QStringLiteral("background %1, expected the theme's %2").arg(bg.name(), t.background.name())));
        // Text and axes read on it: the palette the Qwt plots draw their text with, and on the
        // picture, a good many pixels of readable ink.
        if (auto* pv = qobject_cast<PlotView*>(v.get())) {
            QwtPlot* plot = pv->plot();
            for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text}) {
                const QColor c = plot->palette().color(role);
                QVERIFY2(style::contrast(c, t.background) >= T::minTextContrast,
                         qPrintable(QStringLiteral("plot text %1 on %2").arg(c.name(), t.background.name())));
                const QColor a = plot->axisWidget(QwtAxis::XBottom)->palette().color(role);
                QVERIFY2(style::contrast(a, t.background) >= T::minTextContrast,
                         qPrintable(QStringLiteral("axis %1 on %2").arg(a.name(), t.background.name())));
            }
            const QColor canvas = plot->canvasBackground().color();
            QVERIFY2(canvas == t.background, qPrintable(QStringLiteral("canvas %1, expected %2")
                                                            .arg(canvas.name(), t.background.name())));
        }
        const int readable = readablePixels(image, t.background);
        QVERIFY2(readable >= 2000, qPrintable(QStringLiteral("only %1 pixels read on the background (contrast "
                                                             ">= %2); expected text, axes and lines")
                                                  .arg(readable)
                                                  .arg(T::minTextContrast)));
        const double mean = meanLuminance(image);
        if (t.name == ThemeName::Dark)
            QVERIFY2(mean <= T::maxDarkMeanLuminance,
                     qPrintable(QStringLiteral("dark render's mean luminance %1, expected <= %2")
                                    .arg(mean)
                                    .arg(T::maxDarkMeanLuminance)));
        else
            QVERIFY2(mean >= T::minLightMeanLuminance,
                     qPrintable(QStringLiteral("mean luminance %1, expected >= %2").arg(mean).arg(T::minLightMeanLuminance)));
        // The orbit in the theme's mode colours (the portraits of the limit cycle stick and slip
        // both ways).
        if (view == QLatin1String("phase-xv") || view == QLatin1String("phase-yv") ||
            view == QLatin1String("sticking-plane")) {
            const char* names[] = {"stick", "slip+", "slip-"};
            for (int i = 0; i < 3; ++i) {
                const int n = pixelsNear(image, t.modes[std::size_t(i)], T::modeColourMatch);
                QVERIFY2(n >= T::minModePixels, qPrintable(QStringLiteral("%1 (%2): %3 pixels, expected >= %4")
                                                               .arg(QLatin1String(names[i]), t.modes[std::size_t(i)].name())
                                                               .arg(n)
                                                               .arg(T::minModePixels)));
            }
        }
    }

    // Projector: the trajectory and equilibrium pens and the markers thicker than the light ones.
    void projectorLines() {
        auto widths = [](ThemeName theme) {
            ThemeScope scope{theme};
            std::unique_ptr<View> v(createView(QStringLiteral("phase-xv")));
            auto* pv = qobject_cast<PlotView*>(v.get());
            QwtPlotCurve* eq = curveTitled(pv->plot(), QStringLiteral("E<sub>PD"));
            QwtPlotCurve* stick = curveTitled(pv->plot(), QStringLiteral("stick"));
            QwtPlotCurve* start = curveTitled(pv->plot(), QStringLiteral("start"));
            return std::array<double, 3>{eq ? eq->pen().widthF() : 0.0, stick ? stick->pen().widthF() : 0.0,
                                         start && start->symbol() ? double(start->symbol()->size().width()) : 0.0};
        };
        const auto light = widths(ThemeName::Light), projector = widths(ThemeName::Projector);
        const char* what[] = {"equilibrium pen", "trajectory (legend) pen", "start marker"};
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(light[std::size_t(i)] > 0, what[i]);
            const double r = projector[std::size_t(i)] / light[std::size_t(i)];
            QVERIFY2(r >= T::minProjectorLineScale - 1e-9 && r <= T::maxProjectorLineScale + 1e-9,
                     qPrintable(QStringLiteral("%1: projector / light = %2, expected %3 to %4")
                                    .arg(QLatin1String(what[i]))
                                    .arg(r)
                                    .arg(T::minProjectorLineScale)
                                    .arg(T::maxProjectorLineScale)));
        }
    }

    // After a theme switch and after presentation mode the views are rebuilt: the sweep's and the
    // atlas's clicks must still set the model's parameters (they said "Loaded K_p = …" and
    // changed nothing when only launchRequested was reconnected).
    void rebuiltAnalysisViewsSetParameters() {
        ExplorerModel model;
        model.computeNow();
        MainWindow window(&model);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QAction* dark = window.action(QStringLiteral("theme_dark"));
        QVERIFY(dark);
        double kp = 11.0;
        for (int round = 0; round < 2; ++round) {
            if (round == 0) {
                dark->trigger();
            } else {
                window.setPresentationMode(true);
                window.setPresentationMode(false);
            }
            for (const char* name : {"sweep", "atlas"}) {
                auto* v = qobject_cast<AnalysisPlotView*>(window.view(QString::fromLatin1(name)));
                QVERIFY2(v, name);
                QVERIFY2(window.analysisController()->attached(v), name);
                kp += 1.5;
                emit v->valuesRequested({QStringLiteral("Kp")}, {kp});
                QVERIFY2(std::abs(model.parameters().Kp - kp) < 1e-12,
                         qPrintable(QStringLiteral("%1 after %2: K_p is %3, expected %4")
                                        .arg(QString::fromLatin1(name), round == 0 ? QStringLiteral("a theme switch")
                                                                                   : QStringLiteral("presentation mode"))
                                        .arg(model.parameters().Kp)
                                        .arg(kp)));
            }
        }
    }

    // The sweep and the atlas made with the window, rebuilt for a theme and rebuilt again for
    // presentation mode (entered and left) are wired alike: a click in each sets the model's
    // parameters, one undo step per click.
    void analysisClicksAreOneUndoStepInEveryBuildOfTheViews() {
        ExplorerModel model;
        model.computeNow();
        MainWindow window(&model);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QUndoStack* undo = window.undoController()->stack();
        QAction* dark = window.action(QStringLiteral("theme_dark"));
        QVERIFY(dark);
        QList<View*> seen;
        double kp = 12.0;
        for (int round = 0; round < 3; ++round) {
            const QString when = round == 0   ? QStringLiteral("made with the window")
                                 : round == 1 ? QStringLiteral("after a theme switch")
                                              : QStringLiteral("after presentation mode");
            if (round == 1) {
                dark->trigger();
            } else if (round == 2) {
                window.setPresentationMode(true);
                window.setPresentationMode(false);
            }
            auto* sweep = qobject_cast<SweepView*>(window.view(QStringLiteral("sweep")));
            auto* atlas = qobject_cast<AtlasView*>(window.view(QStringLiteral("atlas")));
            QVERIFY2(sweep && atlas, qPrintable(when));
            QVERIFY2(!seen.contains(sweep) && !seen.contains(atlas), qPrintable(when + QStringLiteral(": new views")));
            seen << sweep << atlas;
            QVERIFY2(window.analysisController()->attached(sweep) && window.analysisController()->attached(atlas),
                     qPrintable(when));

            // The sweep: a click sets the swept parameter (K_p).
            window.dock(QStringLiteral("sweep"))->raise();
            QTRY_VERIFY2(sweep->scene(), qPrintable(when));
            const double kpBefore = model.parameters().Kp;
            int steps = undo->count();
            kp += 1.5;
            sweep->clickAt(QPointF(kp, 0.1));
            QVERIFY2(!sweep->statusIsError(), qPrintable(sweep->statusText()));
            QVERIFY2(model.parameters().Kp != kpBefore, qPrintable(when + QStringLiteral(": K_p unchanged")));
            QCOMPARE(model.parameters().Kp, kp);
            QCOMPARE(undo->count(), steps + 1);

            // The atlas: a click loads its cell's two values, together.
            window.dock(QStringLiteral("atlas"))->raise();
            QTRY_VERIFY2(atlas->scene(), qPrintable(when));
            const AtlasAxis x = atlas->settings().x, y = atlas->settings().y;
            const Parameters before = model.parameters();
            steps = undo->count();
            const int ix = 3 + round, iy = 5 + round;
            atlas->clickAt(QPointF(x.value(ix), y.value(iy)));
            QVERIFY2(!atlas->statusIsError(), qPrintable(atlas->statusText()));
            QVERIFY2(model.parameters().Kp != before.Kp && model.parameters().Ki != before.Ki,
                     qPrintable(when + QStringLiteral(": K_p or K_i unchanged")));
            QCOMPARE(model.parameters().Kp, x.value(ix));
            QCOMPARE(model.parameters().Ki, y.value(iy));
            QCOMPARE(undo->count(), steps + 1);
        }
    }

    // View ▸ Theme: the window's panels and views follow, the choice is remembered.
    void windowFollowsTheme() {
        QTemporaryDir dir;
        ExplorerSettings settings(dir.filePath(QStringLiteral("settings.ini")));
        ExplorerModel model;
        model.computeNow();
        MainWindow window(&model);
        window.useSettings(&settings);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QAction* dark = window.action(QStringLiteral("theme_dark"));
        QVERIFY(dark);
        View* before = window.view(QStringLiteral("phase-xv"));
        dark->trigger();
        QCOMPARE(currentTheme().name, ThemeName::Dark);
        QCOMPARE(settings.theme(), ThemeName::Dark);
        View* after = window.view(QStringLiteral("phase-xv"));
        QVERIFY2(after && after != before, "the views are rebuilt in the new theme");
        auto* pv = qobject_cast<PlotView*>(after);
        QCOMPARE(pv->plot()->canvasBackground().color(), themeFor(ThemeName::Dark).background);
        QVERIFY2(pv->scene(), "the rebuilt view shows the scene");
        auto* key = window.findChild<QLabel*>(QStringLiteral("modeLegend"));
        QVERIFY2(key && key->text().contains(themeFor(ThemeName::Dark).modes[0].name(), Qt::CaseInsensitive),
                 "the toolbar's colour key shows the dark theme's stick colour");
        // The panels: the application's palette is the dark one, its text readable.
        const QPalette p = QApplication::palette();
        QVERIFY2(p.color(QPalette::Window).lightness() < 80, "dark window background");
        QVERIFY2(style::contrast(p.color(QPalette::WindowText), p.color(QPalette::Window)) >= T::minTextContrast,
                 "panel text readable on the dark window");

        // The whole window grabbed is dark.
        const QImage grab = window.grab().toImage();
        if (qEnvironmentVariableIsSet("STICKSLIP_THEME_RENDERS"))
            grab.save(qEnvironmentVariable("STICKSLIP_THEME_RENDERS") + QStringLiteral("/window-dark.png"));
        const double mean = meanLuminance(grab);
        QVERIFY2(mean <= 0.2, qPrintable(QStringLiteral("dark window's mean luminance %1").arg(mean)));
        window.action(QStringLiteral("theme_light"))->trigger();
        QCOMPARE(settings.theme(), ThemeName::Light);
        QVERIFY(QApplication::palette().color(QPalette::Window).lightness() > 150);
    }

    // The mechanism (Fig. 1) fills its view: block, surface, target and arrows spread over the
    // picture at 16:9 and 4:3, labels apart.
    void mechanismFills_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("16:9 1600x900") << QSize(1600, 900);
        QTest::newRow("16:9 960x540") << QSize(960, 540);
        QTest::newRow("4:3 1200x900") << QSize(1200, 900);
        QTest::newRow("4:3 800x600") << QSize(800, 600);
        QTest::newRow("dock 16:10 640x400") << QSize(640, 400);
    }
    void mechanismFills() {
        QFETCH(QSize, size);
        MechanismView v;
        v.resize(size);
        v.setScene(pid_);
        // At a time the block is away from the target and both forces act.
        const Trajectory& tr = *pid_->main;
        double best = 0, at = tr.t.front();
        for (std::size_t i = 0; i < tr.size(); ++i)
            if (std::abs(tr.x[i]) > best) {
                best = std::abs(tr.x[i]);
                at = tr.t[i];
            }
        v.setPlayhead(at);
        const QRectF target(QPointF(0, 0), QSizeF(size));
        const MechanismView::Figure f = v.figure(target, 96.0);
        QVERIFY(f.valid);
        QRectF used = f.block;
        used |= QRectF(f.controlArrow.p1(), f.controlArrow.p2()).normalized();
        used |= QRectF(f.frictionArrow.p1(), f.frictionArrow.p2()).normalized();
        used |= QRectF(QPointF(f.targetX, f.surfaceY), QSizeF(1, 1));
        used |= QRectF(QPointF(f.targetX - f.metrePx * best, f.surfaceY), QSizeF(2 * f.metrePx * best, 1));
        const double ws = used.width() / size.width();
        QVERIFY2(ws >= T::minMechanismWidthShare,
                 qPrintable(QStringLiteral("the figure spans %1 of the width, expected >= %2").arg(ws).arg(T::minMechanismWidthShare)));
        QVERIFY2(f.block.height() / f.drawing.height() >= T::minBlockHeightShare,
                 qPrintable(QStringLiteral("block %1 px high in a drawing of %2 px, expected >= %3 of it")
                                .arg(f.block.height())
                                .arg(f.drawing.height())
                                .arg(T::minBlockHeightShare)));
        // Everything inside the drawing, the labels apart.
        QVERIFY2(f.drawing.contains(f.block), "the block inside the drawing");
        for (const QLineF& l : {f.controlArrow, f.frictionArrow})
            QVERIFY2(target.contains(l.p2()), "arrow ends inside the view");
        for (int i = 0; i < f.labels.size(); ++i) {
            QVERIFY2(target.contains(f.labels[i]),
                     qPrintable(QStringLiteral("label %1 inside the view").arg(i)));
            for (int j = i + 1; j < f.labels.size(); ++j)
                QVERIFY2(!f.labels[i].intersects(f.labels[j]),
                         qPrintable(QStringLiteral("labels %1 and %2 overlap").arg(f.labelNames[i], f.labelNames[j])));
        }
    }
};

QTEST_MAIN(TstThemes)
#include "tst_themes.moc"
