// Not a test: the cost of measuring and drawing the iteration map's number table (the boxed text
// that changes with every scene), RichTextLite against QwtRichTextEngine (bench_richtext
// [QtTest options], e.g. -iterations 200). "fresh" rows give every iteration a text not seen
// before (a new scene's numbers: parsed and laid out again); "same" rows repeat one text (a
// repaint of the same scene).
#include "viewscenes.h"

#include "ui/style/style.h"
#include "ui/views/plots/iteration_map_view.h"
#include "ui/views/items/legend_items.h"
#include "ui/views/items/plot_common.h"
#include "ui/render/rich_text_lite.h"

#include <qwt_plot.h>
#include <qwt_plot_item.h>

#include <QImage>
#include <QPainter>
#include <QtTest>

using namespace stickslip;
using namespace stickslip::ui;

class BenchRichText : public QObject {
    Q_OBJECT

    QString table_;
    QStringList fresh_;
    const RichTextLite* lite_ = nullptr;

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
        // More distinct texts than the parse cache holds, so each one is new when it comes round.
        for (int i = 0; i < 500; ++i)
            fresh_ << QString(table_).replace(QLatin1String("36 points"), QStringLiteral("%1 points").arg(1000 + i));
    }

    void sizeAndDraw_data() {
        QTest::addColumn<bool>("lite");
        QTest::addColumn<bool>("fresh");
        QTest::newRow("RichTextLite fresh") << true << true;
        QTest::newRow("QwtRichTextEngine fresh") << false << true;
        QTest::newRow("RichTextLite same") << true << false;
        QTest::newRow("QwtRichTextEngine same") << false << false;
    }

    void sizeAndDraw() {
        QFETCH(bool, lite);
        QFETCH(bool, fresh);
        const QwtTextEngine& engine = lite ? static_cast<const QwtTextEngine&>(*lite_) : lite_->fallback();
        QFont font = QGuiApplication::font();
        font.setPointSize(style::axisLabelPointSize);
        const int flags = Qt::AlignLeft | Qt::AlignTop;
        QImage image(640, 200, QImage::Format_ARGB32_Premultiplied);
        int i = 0;
        QBENCHMARK {
            const QString& text = fresh ? fresh_[i++ % fresh_.size()] : table_;
            const QSizeF size = engine.textSize(font, flags, text);
            image.fill(Qt::white);
            QPainter p(&image);
            p.setFont(font);
            p.setPen(Qt::black);
            engine.draw(&p, QRectF(QPointF(4, 4), size), flags, text);
        }
        if (lite) QCOMPARE(lite_->lastPath(), RichTextLite::Path::Lite);
    }
};

QTEST_MAIN(BenchRichText)
#include "bench_richtext.moc"
