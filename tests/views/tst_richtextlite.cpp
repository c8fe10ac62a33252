// The light rich-text engine (ui/render/rich_text_lite.h) against Qwt's QwtRichTextEngine: the sizes
// of the views' real texts, where the ink goes, which texts fall back, sub- and superscripts,
// alignment. Writes the iteration map's number table rendered by both engines side by side to
// $RICHTEXT_PNG_DIR (default: the working directory) as richtext-map-table.png, for looking at.
#include "richtext_tolerances.h"
#include "viewscenes.h"

#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/plots/iteration_map_view.h"
#include "ui/views/items/legend_items.h"
#include "ui/views/plots/phase_xv_view.h"
#include "ui/views/items/plot_common.h"
#include "ui/views/frame/plot_view.h"
#include "ui/render/rich_text_lite.h"

#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_text.h>

#include <QDir>
#include <QImage>
#include <QPainter>
#include <QTextDocument>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
namespace tol = richtexttolerance;

namespace {

QFont labelFont(int pointSize = style::axisLabelPointSize) {
    QFont f = QGuiApplication::font();
    f.setPointSize(pointSize);
    return f;
}

// The bounding box of the dark pixels (empty: none).
QRect inkBox(const QImage& image) {
    int left = image.width(), right = -1, top = image.height(), bottom = -1;
    for (int y = 0; y < image.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x)
            if (qGray(line[x]) < tol::inkThreshold) {
                left = std::min(left, x);
                right = std::max(right, x);
                top = std::min(top, y);
                bottom = std::max(bottom, y);
            }
    }
    return right < 0 ? QRect() : QRect(QPoint(left, top), QPoint(right, bottom));
}

QImage render(const QwtTextEngine& engine, const QString& text, const QFont& font, const QRect& rect, int flags,
              QSize size) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setFont(font);
    p.setPen(Qt::black);
    engine.draw(&p, rect, flags, text);
    p.end();
    return image;
}

struct Sample {
    QString what;
    QString text;
    QFont font;
};

QString show(const QRect& r) {
    return QStringLiteral("(%1, %2) %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

}  // namespace

class TestRichTextLite : public QObject {
    Q_OBJECT

    RichTextLite* lite_ = nullptr;
    ScenePtr withReference_;
    std::vector<Sample> samples_;
    QString mapTable_;
    double largestViewDiff_ = 0.0;
    double largestWidthDiff_ = 0.0, largestHeightDiff_ = 0.0;
    QString largestWhat_;

    // Every rich text a view of `scene` shows: plot items' titles (legend labels), axis titles and
    // the boxed texts with their shorter variants.
    void collect(const ScenePtr& scene, const QString& sceneName) {
        for (const QString& name : viewNames()) {
            std::unique_ptr<View> view(createView(name));
            auto* plotView = dynamic_cast<PlotView*>(view.get());
            if (!plotView) continue;
            view->resize(900, 700);
            view->setScene(scene);
            QwtPlot* plot = plotView->plot();
            auto add = [&](const QString& what, const QwtText& t, const QFont& fallbackFont) {
                if (t.isEmpty()) return;
                // QwtText does not tell its format: the texts with markup are the ones that matter.
                if (!Qt::mightBeRichText(t.text())) return;
                const QFont f = t.testPaintAttribute(QwtText::PaintUsingTextFont) ? t.font() : fallbackFont;
                samples_.push_back({QStringLiteral("%1 %2 %3").arg(sceneName, name, what), t.text(), f});
            };
            for (int axis = 0; axis < QwtAxis::AxisPositions; ++axis)
                add(QStringLiteral("axis %1").arg(axis), plot->axisTitle(axis), plot->axisFont(axis));
            for (QwtPlotItem* item : plot->itemList()) {
                add(QStringLiteral("item"), item->title(), labelFont(style::legendPointSize));
                if (item->rtti() == RttiAdaptiveTextBox) {
                    const auto* box = static_cast<const AdaptiveTextBox*>(item);
                    for (int i = 0; i < box->variants().size(); ++i) {
                        add(QStringLiteral("text box variant %1").arg(i), box->variants()[i], labelFont());
                        if (name == QLatin1String("iteration-map") && i == 0 &&
                            box->variants()[i].text().contains(QLatin1String("<table")))
                            mapTable_ = box->variants()[i].text();
                    }
                }
            }
        }
    }

private slots:
    void initTestCase() {
        installRichTextLite();
        lite_ = installedRichTextLite();
        QVERIFY2(lite_, "installRichTextLite() must install an engine");
        QVERIFY2(QwtText::textEngine(QwtText::RichText) == lite_, "the RichText engine must be the lite one");
        QVERIFY2(QwtText::textEngine(QStringLiteral("x<sub>0</sub>"), QwtText::AutoText) == lite_,
                 "AutoText detected as rich text must resolve to the lite engine");
        QVERIFY2(QwtText::textEngine(QStringLiteral("plain"), QwtText::AutoText) !=
                     static_cast<const QwtTextEngine*>(lite_),
                 "plain AutoText stays with the plain engine");

        // The real generators' strings: the Table 2-4 PID scene with its map and cycle, the same
        // with a pinned reference run (the phase planes' key then names both), the PD scene.
        const ScenePtr pid = testscenes::pidScene();
        auto withReference = std::make_shared<Scene>(*pid);
        withReference->reference = testscenes::pidScene("table3-b2");
        withReference->referenceSummary = "Coulomb · b = 2";
        collect(pid, QStringLiteral("pid"));
        collect(withReference, QStringLiteral("pid+reference"));
        withReference_ = withReference;
        collect(testscenes::pdScene(), QStringLiteral("pd"));
        QVERIFY2(!mapTable_.isEmpty(), "expected the iteration map's number table among the texts");

        // Representative strings of the other kinds, as the views write them.
        const QFont f = labelFont();
        for (const auto& [what, text] : std::vector<std::pair<QString, QString>>{
                 {QStringLiteral("sub/sup/i/b"),
                  QStringLiteral("<i>F</i><sub>s</sub> = <b>1.5</b> N, e<sup>−v/v<sub>0</sub></sup>")},
                 {QStringLiteral("entities"), QStringLiteral("a &lt; b &amp;&amp; c &gt; d &minus;1&nbsp;&#949; &#x3b1;")},
                 {QStringLiteral("font colour"), QStringLiteral("<font color=\"#c00000\">stick</font> and slip")},
                 {QStringLiteral("small"), QStringLiteral("value<br><small>20 points, x<sub>i</sub> ∈ [0, 1] m</small>")},
                 {QStringLiteral("bold colour span"),
                  QStringLiteral("<span style='color:#336699; font-weight:bold'>S<sub>1</sub></span> plane")},
                 {QStringLiteral("spaces around breaks"), QStringLiteral("  a  <br>  b <b> c </b> d&nbsp; <br><br>e")},
                 {QStringLiteral("text before a table, centred header, right cell"),
                  QStringLiteral("numbers<table cellspacing=\"2\" cellpadding=\"3\"><tr><th>wide header</th><th>h</th></tr>"
                                 "<tr><td align=\"right\">1</td><td align=\"center\">x<sup>2</sup></td></tr>"
                                 "<tr><td>12345</td></tr></table>")},
                 {QStringLiteral("spaces in cells"),
                  QStringLiteral("<table cellspacing=\"0\"><tr><td> a  b </td><td>\n c </td></tr></table>")},
                 {QStringLiteral("table, then text"), QStringLiteral("<table><tr><td>a</td><td>b</td></tr></table>after")},
                 {QStringLiteral("overhanging last glyphs"), QStringLiteral("<b>header</b><br><i>f</i><br>x<sub>r</sub>")},
                 {QStringLiteral("leading and trailing break"), QStringLiteral("<br>middle<br>")},
                 {QStringLiteral("overlay key"),
                  QStringLiteral("<span style='color:#8fb3d9'>━━</span> cycle, T = 3.21 s<br>"
                                 "<span style='color:#999999'>╌╌</span> reference (dashed)")},
             })
            samples_.push_back({what, text, f});
        QVERIFY(samples_.size() > 20);
    }

    void sizesMatchQwt_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QFont>("font");
        int i = 0;
        for (const Sample& s : samples_)
            QTest::addRow("%d %s", i++, qPrintable(s.what)) << s.text << s.font;
    }

    void sizesMatchQwt() {
        QFETCH(QString, text);
        QFETCH(QFont, font);
        QCOMPARE(lite_->pathFor(text, font), RichTextLite::Path::Lite);
        const QSizeF lite = lite_->textSize(font, Qt::AlignLeft | Qt::AlignTop, text);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        const QSizeF qwt = lite_->fallback().textSize(font, Qt::AlignLeft | Qt::AlignTop, text);
        const double dw = std::abs(lite.width() - qwt.width()), dh = std::abs(lite.height() - qwt.height());
        if (std::max(dw, dh) > std::max(largestWidthDiff_, largestHeightDiff_))
            largestWhat_ = QString::fromLatin1(QTest::currentDataTag());
        largestWidthDiff_ = std::max(largestWidthDiff_, dw);
        largestHeightDiff_ = std::max(largestHeightDiff_, dh);
        QVERIFY2(dw <= tol::size && dh <= tol::size,
                 qPrintable(QStringLiteral("lite %1×%2, QwtRichTextEngine %3×%4: expected within %5 px for \"%6\"")
                                .arg(lite.width()).arg(lite.height()).arg(qwt.width()).arg(qwt.height())
                                .arg(tol::size).arg(text)));
    }

    void inkWithinMeasuredBox_data() { sizesMatchQwt_data(); }

    void inkWithinMeasuredBox() {
        QFETCH(QString, text);
        QFETCH(QFont, font);
        const QSizeF size = lite_->textSize(font, Qt::AlignLeft | Qt::AlignTop, text);
        const QRect box(QPoint(20, 20), size.toSize());
        const QImage image = render(*lite_, text, font, box, Qt::AlignLeft | Qt::AlignTop,
                                    box.size() + QSize(40, 40));
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        const QRect ink = inkBox(image);
        QVERIFY2(!ink.isEmpty(), qPrintable(QStringLiteral("nothing drawn for \"%1\"").arg(text)));
        const QRect allowed = box.adjusted(-tol::inkOutside, -tol::inkOutside, tol::inkOutside, tol::inkOutside);
        QVERIFY2(allowed.contains(ink),
                 qPrintable(QStringLiteral("ink %1 outside the measured box %2 for \"%3\"")
                                .arg(show(ink), show(box), text)));
        // And where QwtRichTextEngine puts it.
        const QRect qwtInk = inkBox(render(lite_->fallback(), text, font, box, Qt::AlignLeft | Qt::AlignTop,
                                           box.size() + QSize(40, 40)));
        const int d = std::max({std::abs(ink.left() - qwtInk.left()), std::abs(ink.right() - qwtInk.right()),
                                std::abs(ink.top() - qwtInk.top()), std::abs(ink.bottom() - qwtInk.bottom())});
        QVERIFY2(d <= tol::inkPosition,
                 qPrintable(QStringLiteral("lite ink %1, QwtRichTextEngine ink %2: expected within %3 px for \"%4\"")
                                .arg(show(ink), show(qwtInk)).arg(tol::inkPosition).arg(text)));
    }

    void unknownMarkupFallsBack_data() {
        QTest::addColumn<QString>("text");
        QTest::newRow("paragraph") << QStringLiteral("<p>one</p><p>two</p>");
        QTest::newRow("div") << QStringLiteral("<div style='margin-left:8px'>x</div>");
        QTest::newRow("table border") << QStringLiteral("<table border=\"1\"><tr><td>a</td></tr></table>");
        QTest::newRow("cell padding style") << QStringLiteral("<table><tr><td style='padding-right:10px'>a</td></tr></table>");
        QTest::newRow("span font-size") << QStringLiteral("<span style='font-size:20pt'>big</span>");
        QTest::newRow("font size") << QStringLiteral("<font size=\"5\">big</font>");
        QTest::newRow("unknown entity") << QStringLiteral("a &spades; b");
        QTest::newRow("image") << QStringLiteral("<img src=\"x.png\"> x<sub>0</sub>");
        QTest::newRow("mismatched close") << QStringLiteral("<b>a<i>b</b></i>");
        QTest::newRow("two tables") << QStringLiteral("<table><tr><td>a</td></tr></table>x<table><tr><td>b</td></tr></table>");
        QTest::newRow("break after a table") << QStringLiteral("<table><tr><td>a</td></tr></table><br>after");
        QTest::newRow("nested table")
            << QStringLiteral("<table><tr><td><table><tr><td>a</td></tr></table></td></tr></table>");
    }

    void unknownMarkupFallsBack() {
        QFETCH(QString, text);
        const QFont font = labelFont();
        QCOMPARE(lite_->pathFor(text, font), RichTextLite::Path::Fallback);
        const QSizeF size = lite_->textSize(font, Qt::AlignLeft, text);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Fallback);
        QCOMPARE(size, lite_->fallback().textSize(font, Qt::AlignLeft, text));
        QVERIFY2(!lite_->lastFallbackReason().isEmpty(), "a fallback names its reason");
        render(*lite_, text, font, QRect(0, 0, 300, 100), Qt::AlignLeft, QSize(300, 100));
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Fallback);
    }

    void wordWrapFallsBackWhenItWouldWrap() {
        const QString text = QStringLiteral("x<sub>0</sub> = 0.3 m, the start of the cobweb on S<sub>1</sub>");
        const QFont font = labelFont();
        const QSizeF natural = lite_->textSize(font, Qt::AlignLeft | Qt::TextWordWrap, text);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        // Wide enough: one line, laid out here.
        const double wide = lite_->heightForWidth(font, Qt::AlignLeft | Qt::TextWordWrap, text, natural.width() + 50);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        QCOMPARE(wide, natural.height());
        render(*lite_, text, font, QRect(0, 0, int(natural.width()) + 50, 60), Qt::AlignLeft | Qt::TextWordWrap,
               QSize(400, 60));
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        // Narrower: QTextDocument wraps it.
        const double narrow =
            lite_->heightForWidth(font, Qt::AlignLeft | Qt::TextWordWrap, text, natural.width() / 2);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Fallback);
        QVERIFY2(narrow > 1.5 * natural.height(),
                 qPrintable(QStringLiteral("wrapped height %1 for one line of %2: expected two lines or more")
                                .arg(narrow).arg(natural.height())));
        render(*lite_, text, font, QRect(0, 0, int(natural.width() / 2), 100), Qt::AlignLeft | Qt::TextWordWrap,
               QSize(400, 100));
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Fallback);
        // Justified text is QTextDocument's too.
        QCOMPARE(lite_->pathFor(text, font, Qt::AlignJustify), RichTextLite::Path::Fallback);
    }

    void scriptsSitBelowAndAboveTheBaseline_data() {
        QTest::addColumn<int>("script");
        QTest::newRow("subscript") << -1;
        QTest::newRow("superscript") << 1;
    }

    void scriptsSitBelowAndAboveTheBaseline() {
        // "H" then a scripted "H": the base glyph's ink spans the baseline to the cap height; the
        // script's is smaller and lowered or raised, where QTextDocument puts it.
        QFETCH(int, script);
        const QFont font = labelFont(20);
        const QString tag = script < 0 ? QStringLiteral("sub") : QStringLiteral("sup");
        const QString text = QStringLiteral("H<%1>H</%1>").arg(tag);
        const double baseWidth = QFontMetricsF(font).horizontalAdvance(QStringLiteral("H"));
        const QRect rect(10, 10, 200, 80);
        for (const QwtTextEngine* engine : {static_cast<const QwtTextEngine*>(lite_), &lite_->fallback()}) {
            const QImage image = render(*engine, text, font, rect, Qt::AlignLeft | Qt::AlignTop, QSize(220, 100));
            const int split = rect.left() + int(std::ceil(baseWidth));
            const QRect base = inkBox(image.copy(0, 0, split, image.height()));
            QRect scripted = inkBox(image.copy(split, 0, image.width() - split, image.height()));
            QVERIFY2(!base.isEmpty() && !scripted.isEmpty(), "both glyphs drawn");
            QVERIFY2(scripted.height() < base.height(),
                     qPrintable(QStringLiteral("script %1 px high, base %2: expected smaller")
                                    .arg(scripted.height()).arg(base.height())));
            if (script < 0)
                QVERIFY2(scripted.bottom() >= base.bottom() + tol::scriptShift,
                         qPrintable(QStringLiteral("subscript bottom %1, base bottom %2: expected below")
                                        .arg(scripted.bottom()).arg(base.bottom())));
            else
                QVERIFY2(scripted.top() <= base.top() - tol::scriptShift,
                         qPrintable(QStringLiteral("superscript top %1, base top %2: expected above")
                                        .arg(scripted.top()).arg(base.top())));
        }
        const QImage liteImage = render(*lite_, text, font, rect, Qt::AlignLeft | Qt::AlignTop, QSize(220, 100));
        const QImage qwtImage =
            render(lite_->fallback(), text, font, rect, Qt::AlignLeft | Qt::AlignTop, QSize(220, 100));
        const QRect a = inkBox(liteImage), b = inkBox(qwtImage);
        QVERIFY2(std::abs(a.top() - b.top()) <= tol::inkPosition && std::abs(a.bottom() - b.bottom()) <= tol::inkPosition,
                 qPrintable(QStringLiteral("lite ink %1, QwtRichTextEngine ink %2").arg(show(a), show(b))));
    }

    void alignmentFlagsMoveTheText_data() {
        QTest::addColumn<int>("flags");
        QTest::newRow("left top") << int(Qt::AlignLeft | Qt::AlignTop);
        QTest::newRow("right top") << int(Qt::AlignRight | Qt::AlignTop);
        QTest::newRow("centre") << int(Qt::AlignHCenter | Qt::AlignVCenter);
        QTest::newRow("left bottom") << int(Qt::AlignLeft | Qt::AlignBottom);
        QTest::newRow("right bottom") << int(Qt::AlignRight | Qt::AlignBottom);
    }

    void alignmentFlagsMoveTheText() {
        QFETCH(int, flags);
        const QString text = QStringLiteral("x<sub>0</sub> = 0.3 m<br><b>stable</b>");
        const QFont font = labelFont();
        const QRect rect(10, 10, 300, 120);
        const QImage image = render(*lite_, text, font, rect, flags, QSize(320, 140));
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        const QRect ink = inkBox(image);
        const int gap = 40;  // the text is about 90 px wide and 40 high in the 300 × 120 rectangle
        if (flags & Qt::AlignLeft) QVERIFY2(ink.left() - rect.left() < gap, qPrintable(show(ink)));
        if (flags & Qt::AlignRight) QVERIFY2(rect.right() - ink.right() < gap, qPrintable(show(ink)));
        if (flags & Qt::AlignHCenter)
            QVERIFY2(std::abs(ink.center().x() - rect.center().x()) < gap / 2, qPrintable(show(ink)));
        if (flags & Qt::AlignTop) QVERIFY2(ink.top() - rect.top() < gap, qPrintable(show(ink)));
        if (flags & Qt::AlignBottom) QVERIFY2(rect.bottom() - ink.bottom() < gap, qPrintable(show(ink)));
        if (flags & Qt::AlignVCenter)
            QVERIFY2(std::abs(ink.center().y() - rect.center().y()) < gap / 2, qPrintable(show(ink)));
        // Where QwtRichTextEngine puts it for the same flags.
        const QRect qwtInk = inkBox(render(lite_->fallback(), text, font, rect, flags, QSize(320, 140)));
        const int d = std::max({std::abs(ink.left() - qwtInk.left()), std::abs(ink.right() - qwtInk.right()),
                                std::abs(ink.top() - qwtInk.top()), std::abs(ink.bottom() - qwtInk.bottom())});
        QVERIFY2(d <= tol::inkPosition,
                 qPrintable(QStringLiteral("lite ink %1, QwtRichTextEngine ink %2: expected within %3 px")
                                .arg(show(ink), show(qwtInk)).arg(tol::inkPosition)));
    }

    void colourSpansAndPenAreRespected() {
        const QFont font = labelFont(16);
        const QString text = QStringLiteral("<span style='color:#ff0000'>━━</span> key");
        QImage image(QSize(200, 50), QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter p(&image);
        p.setFont(font);
        p.setPen(QColor(0, 0, 255));
        lite_->draw(&p, QRectF(5, 5, 190, 40), Qt::AlignLeft | Qt::AlignTop, text);
        p.end();
        int red = 0, blue = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                if (c.red() > 200 && c.green() < 80 && c.blue() < 80) ++red;
                if (c.blue() > 200 && c.red() < 80 && c.green() < 80) ++blue;
            }
        QVERIFY2(red > 10, "the span's colour");
        QVERIFY2(blue > 10, "the painter's pen for the rest");
    }

    void mapTableSideBySide() {
        // The number table as the iteration map writes it, drawn by both engines next to each
        // other: look at the PNG (columns aligned, nothing clipped, bold headers).
        const QFont font = labelFont();
        const int flags = Qt::AlignLeft | Qt::AlignTop;
        const QSizeF lite = lite_->textSize(font, flags, mapTable_);
        QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
        const QSizeF qwt = lite_->fallback().textSize(font, flags, mapTable_);
        const int w = int(std::ceil(std::max(lite.width(), qwt.width()))) + 20;
        const int h = int(std::ceil(std::max(lite.height(), qwt.height()))) + 20;
        QImage both(2 * w, h + 20, QImage::Format_ARGB32_Premultiplied);
        both.fill(Qt::white);
        QPainter p(&both);
        p.setFont(font);
        p.setPen(Qt::black);
        lite_->draw(&p, QRectF(10, 30, lite.width(), lite.height()), flags, mapTable_);
        lite_->fallback().draw(&p, QRectF(w + 10, 30, qwt.width(), qwt.height()), flags, mapTable_);
        p.setPen(QColor(200, 0, 0));
        p.drawText(QPointF(10, 16), QStringLiteral("RichTextLite"));
        p.drawText(QPointF(w + 10, 16), QStringLiteral("QwtRichTextEngine"));
        p.setPen(QColor(0, 160, 0, 120));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(10, 30, lite.width(), lite.height()));
        p.drawRect(QRectF(w + 10, 30, qwt.width(), qwt.height()));
        p.end();
        const QString dir = qEnvironmentVariable("RICHTEXT_PNG_DIR", QDir::currentPath());
        QVERIFY(both.save(QDir(dir).filePath(QStringLiteral("richtext-map-table.png"))));
        // The two halves hold the same ink, in the same place.
        const QRect a = inkBox(both.copy(0, 25, w, h - 5)), b = inkBox(both.copy(w, 25, w, h - 5));
        QVERIFY2(std::abs(a.left() - b.left()) <= tol::inkPosition && std::abs(a.right() - b.right()) <= tol::inkPosition &&
                     std::abs(a.top() - b.top()) <= tol::inkPosition &&
                     std::abs(a.bottom() - b.bottom()) <= tol::inkPosition,
                 qPrintable(QStringLiteral("lite ink %1, QwtRichTextEngine ink %2").arg(show(a), show(b))));
    }

    void viewsRenderAsWithQwtsEngine_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("dpi");
        for (const QString& name : viewNames())
            for (int dpi : {96, 192}) QTest::addRow("%s %d dpi", qPrintable(name), dpi) << name << dpi;
    }

    void viewsRenderAsWithQwtsEngine() {
        // Every view drawn twice, each time by a new view (the views cache their text pictures):
        // once with this engine, once with every text sent to QwtRichTextEngine.
        QFETCH(QString, name);
        QFETCH(int, dpi);
        const QSize size = dpi == 96 ? QSize(900, 650) : QSize(1800, 1300);
        auto renderWith = [&](bool bypass) {
            lite_->setBypass(bypass);
            std::unique_ptr<View> view(createView(name));
            view->resize(900, 650);
            view->setScene(withReference_);
            const QImage image = renderViewImage(*view, size, dpi);
            lite_->setBypass(false);
            return image;
        };
        const QImage lite = renderWith(false), qwt = renderWith(true);
        QCOMPARE(lite.size(), qwt.size());
        int differing = 0;
        for (int y = 0; y < lite.height(); ++y) {
            const QRgb* a = reinterpret_cast<const QRgb*>(lite.constScanLine(y));
            const QRgb* b = reinterpret_cast<const QRgb*>(qwt.constScanLine(y));
            for (int x = 0; x < lite.width(); ++x)
                if (std::max({std::abs(qRed(a[x]) - qRed(b[x])), std::abs(qGreen(a[x]) - qGreen(b[x])),
                              std::abs(qBlue(a[x]) - qBlue(b[x]))}) > tol::pixelLevel)
                    ++differing;
        }
        const double fraction = double(differing) / (lite.width() * lite.height());
        largestViewDiff_ = std::max(largestViewDiff_, fraction);
        if (fraction > 0 && qEnvironmentVariableIsSet("RICHTEXT_PNG_DIR")) {
            const QDir dir(qEnvironmentVariable("RICHTEXT_PNG_DIR"));
            lite.save(dir.filePath(QStringLiteral("view-%1-%2-lite.png").arg(name).arg(dpi)));
            qwt.save(dir.filePath(QStringLiteral("view-%1-%2-qwt.png").arg(name).arg(dpi)));
        }
        QVERIFY2(fraction <= tol::viewPixels,
                 qPrintable(QStringLiteral("%1 of the pixels differ from the render with QwtRichTextEngine: "
                                           "expected at most %2")
                                .arg(fraction).arg(tol::viewPixels)));
    }

    void cleanupTestCase() {
        qInfo("largest fraction of a view's pixels that differ from the render with QwtRichTextEngine: %.5f",
              largestViewDiff_);
        qInfo("largest size difference against QwtRichTextEngine over %d texts: width %.3f px, height %.3f px (%s)",
              int(samples_.size()), largestWidthDiff_, largestHeightDiff_, qPrintable(largestWhat_));
    }
};

QTEST_MAIN(TestRichTextLite)
#include "tst_richtextlite.moc"
