// Not a test: the cost of measuring and drawing the iteration map's number table (the boxed text
// that changes with every scene), RichTextLite against QwtRichTextEngine and against two cached
// ways of drawing Qwt's layout (bench_richtext [QtTest options], e.g. -iterations 200):
// - QStaticText: the text laid out once (QStaticText::prepare, a QTextDocument layout for rich
//   text) and drawn from its glyph cache, kept in a cache keyed by the text and the font;
// - QwtText cached: the text measured and drawn once by QwtRichTextEngine into a QPixmap, kept in
//   a cache keyed by the text and the font, and the pixmap drawn.
// "fresh" rows give every iteration a text not seen before (a new scene's numbers: parsed and laid
// out again, a cache miss); "same" rows repeat one text (a repaint of the same scene, a cache hit).
// Every iteration measures the text and draws it once, as a paint of the map view does.
#include "viewscenes.h"

#include "ui/style/style.h"
#include "ui/views/plots/iteration_map_view.h"
#include "ui/views/items/legend_items.h"
#include "ui/views/items/plot_common.h"
#include "ui/render/rich_text_lite.h"

#include <qwt_plot.h>
#include <qwt_plot_item.h>

#include <QCache>
#include <QImage>
#include <QPainter>
#include <QPixmap>
#include <QStaticText>
#include <QtTest>

#include <cmath>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

enum class Way { Lite, Qwt, StaticText, QwtPixmap };

// The cache an item would keep: at most as many texts as RichTextLite's parse cache holds.
constexpr int cachedTexts = 64;

QString cacheKey(const QFont& font, const QString& text) { return font.key() + QLatin1Char('\n') + text; }

// A text laid out by QStaticText (rich text: QTextDocument's layout, not wrapped, as Qwt's),
// prepared for `font`.
struct StaticTexts {
    QCache<QString, QStaticText> cache{cachedTexts};
    const QStaticText& get(const QFont& font, const QString& text) {
        const QString key = cacheKey(font, text);
        if (QStaticText* hit = cache.object(key)) return *hit;
        auto* t = new QStaticText(text);
        t->setTextFormat(Qt::RichText);
        t->setPerformanceHint(QStaticText::AggressiveCaching);
        QTextOption option = t->textOption();
        option.setWrapMode(QTextOption::NoWrap);
        t->setTextOption(option);
        t->prepare(QTransform(), font);
        cache.insert(key, t);
        return *cache.object(key);
    }
};

// A text measured and drawn once by `engine` (QwtRichTextEngine) into a transparent pixmap.
struct PixmapTexts {
    const QwtTextEngine* engine = nullptr;
    QCache<QString, QPixmap> cache{cachedTexts};
    const QPixmap& get(const QFont& font, int flags, const QString& text) {
        const QString key = cacheKey(font, text);
        if (QPixmap* hit = cache.object(key)) return *hit;
        const QSizeF size = engine->textSize(font, flags, text);
        auto* pixmap = new QPixmap(QSize(int(std::ceil(size.width())), int(std::ceil(size.height()))));
        pixmap->fill(Qt::transparent);
        QPainter p(pixmap);
        p.setFont(font);
        p.setPen(Qt::black);
        engine->draw(&p, QRectF(QPointF(0, 0), size), flags, text);
        p.end();
        cache.insert(key, pixmap);
        return *cache.object(key);
    }
};

}  // namespace

class BenchRichText : public QObject {
    Q_OBJECT

    QString table_;
    QStringList fresh_;
    const RichTextLite* lite_ = nullptr;

    QFont font() const {
        QFont f = QGuiApplication::font();
        f.setPointSize(style::axisLabelPointSize);
        return f;
    }

    static constexpr int flags = Qt::AlignLeft | Qt::AlignTop;

    // The table drawn one way.
    QImage drawn(Way way) const {
        QImage image(800, 280, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter p(&image);
        p.setFont(font());
        p.setPen(Qt::black);
        if (way == Way::StaticText) {
            StaticTexts statics;
            p.drawStaticText(QPointF(4, 4), statics.get(font(), table_));
        } else if (way == Way::QwtPixmap) {
            PixmapTexts pixmaps;
            pixmaps.engine = &lite_->fallback();
            p.drawPixmap(QPointF(4, 4), pixmaps.get(font(), flags, table_));
        } else {
            const QwtTextEngine& e = way == Way::Lite ? static_cast<const QwtTextEngine&>(*lite_) : lite_->fallback();
            e.draw(&p, QRectF(QPointF(4, 4), e.textSize(font(), flags, table_)), flags, table_);
        }
        return image;
    }

private slots:
    void initTestCase() {
        installRichTextLite();
        lite_ = installedRichTextLite();
        IterationMapView view;
        view.resize(900, 700);
        view.setScene(testscenes::pidScene());
        for (QwtPlotItem* item : view.plot()->itemList())
            if (item->rtti() == RttiAdaptiveTextBox)
                for (const QwtText& t : static_cast<const AdaptiveTextBox*>(item)->variants())
                    if (t.text().contains(QLatin1String("<table"))) table_ = t.text();
        QVERIFY(!table_.isEmpty());
        QVERIFY(table_.contains(QLatin1String("36 points")));
        // More distinct texts than the caches hold, so each one is new when it comes round.
        for (int i = 0; i < 500; ++i)
            fresh_ << QString(table_).replace(QLatin1String("36 points"), QStringLiteral("%1 points").arg(1000 + i));

        // What each way measures for the table, against Qwt's own layout.
        const QSizeF qwt = lite_->fallback().textSize(font(), flags, table_);
        StaticTexts statics;
        const QSizeF st = statics.get(font(), table_).size();
        const QSizeF lite = lite_->textSize(font(), flags, table_);
        // Each way's pixels of the table against QwtRichTextEngine's (0: the same picture).
        QStringList differing;
        const QImage reference = drawn(Way::Qwt);
        for (Way w : {Way::Lite, Way::StaticText, Way::QwtPixmap}) {
            const QImage image = drawn(w);
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) n += image.pixel(x, y) != reference.pixel(x, y);
            differing << QString::number(n);
        }
        qInfo("pixels of the table that differ from QwtRichTextEngine's: RichTextLite %s, QStaticText %s, "
              "QwtText cached %s", qPrintable(differing[0]), qPrintable(differing[1]), qPrintable(differing[2]));
        qInfo("table measured: QwtRichTextEngine %.1f x %.1f, RichTextLite %.1f x %.1f, QStaticText %.1f x %.1f",
              qwt.width(), qwt.height(), lite.width(), lite.height(), st.width(), st.height());
    }

    void sizeAndDraw_data() {
        QTest::addColumn<int>("way");
        QTest::addColumn<bool>("fresh");
        QTest::newRow("RichTextLite fresh") << int(Way::Lite) << true;
        QTest::newRow("QwtRichTextEngine fresh") << int(Way::Qwt) << true;
        QTest::newRow("QStaticText fresh") << int(Way::StaticText) << true;
        QTest::newRow("QwtText cached in a QPixmap fresh") << int(Way::QwtPixmap) << true;
        QTest::newRow("RichTextLite same") << int(Way::Lite) << false;
        QTest::newRow("QwtRichTextEngine same") << int(Way::Qwt) << false;
        QTest::newRow("QStaticText same") << int(Way::StaticText) << false;
        QTest::newRow("QwtText cached in a QPixmap same") << int(Way::QwtPixmap) << false;
    }

    void sizeAndDraw() {
        QFETCH(int, way);
        QFETCH(bool, fresh);
        const QwtTextEngine& engine =
            way == int(Way::Lite) ? static_cast<const QwtTextEngine&>(*lite_) : lite_->fallback();
        const QFont f = font();
        StaticTexts statics;
        PixmapTexts pixmaps;
        pixmaps.engine = &lite_->fallback();
        QImage image(640, 200, QImage::Format_ARGB32_Premultiplied);
        int i = 0;
        QBENCHMARK {
            const QString& text = fresh ? fresh_[i++ % fresh_.size()] : table_;
            image.fill(Qt::white);
            QPainter p(&image);
            p.setFont(f);
            p.setPen(Qt::black);
            if (way == int(Way::StaticText)) {
                const QStaticText& t = statics.get(f, text);
                if (t.size().isEmpty()) QFAIL("empty static text");
                p.drawStaticText(QPointF(4, 4), t);
            } else if (way == int(Way::QwtPixmap)) {
                const QPixmap& pixmap = pixmaps.get(f, flags, text);
                if (pixmap.isNull()) QFAIL("empty pixmap");
                p.drawPixmap(QPointF(4, 4), pixmap);
            } else {
                const QSizeF size = engine.textSize(f, flags, text);
                engine.draw(&p, QRectF(QPointF(4, 4), size), flags, text);
            }
        }
        if (way == int(Way::Lite)) QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
    }
};

QTEST_MAIN(BenchRichText)
#include "bench_richtext.moc"
