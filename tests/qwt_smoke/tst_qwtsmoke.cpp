// Smoke test for the Qwt (Qt 6) dependency: build a plot with a curve, export
// it to PNG with QwtPlotRenderer::renderDocument and check the image.
#include <QtTest>

#include <QColor>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QPen>
#include <QPointF>
#include <QSet>
#include <QTemporaryDir>
#include <QVector>

#include <qwt_global.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_renderer.h>

#include <cmath>

class TstQwtSmoke : public QObject
{
    Q_OBJECT

private slots:
    void version();
    void renderPng();
};

void TstQwtSmoke::version()
{
    // Qwt supports Qt 6 from 6.2 on.
    QVERIFY2(QWT_VERSION >= 0x060200, QWT_VERSION_STR);
    QCOMPARE(QT_VERSION_MAJOR, 6);
}

void TstQwtSmoke::renderPng()
{
    QwtPlot plot;
    plot.setTitle(QStringLiteral("qwt smoke test"));
    plot.setCanvasBackground(QColor(Qt::white));
    plot.setAxisTitle(QwtPlot::xBottom, QStringLiteral("t"));
    plot.setAxisTitle(QwtPlot::yLeft, QStringLiteral("x(t)"));

    QVector<QPointF> samples;
    for (int i = 0; i <= 400; ++i) {
        const double t = 0.025 * i;
        samples.append(QPointF(t, std::sin(t)));
    }
    auto *curve = new QwtPlotCurve(QStringLiteral("sin"));  // owned by the plot
    curve->setPen(QColor(Qt::blue), 3.0);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->setSamples(samples);
    curve->attach(&plot);
    plot.resize(800, 500);
    plot.replot();

    QTemporaryDir dir;
    QVERIFY2(dir.isValid(), qPrintable(dir.errorString()));
    const QString fileName = dir.filePath(QStringLiteral("plot.png"));

    // 80 mm x 50 mm at 254 dpi (10 px/mm) = 800 x 500 pixels.
    const QSizeF sizeMM(80.0, 50.0);
    const int resolution = 254;
    const QSize expectedSize(800, 500);

    QwtPlotRenderer renderer;
    renderer.renderDocument(&plot, fileName, QStringLiteral("png"), sizeMM, resolution);

    QVERIFY2(QFileInfo::exists(fileName), qPrintable(fileName));
    QVERIFY(QFileInfo(fileName).size() > 0);
    QCOMPARE(QImageReader(fileName).format(), QByteArray("png"));

    QImage image;
    QVERIFY2(image.load(fileName), qPrintable(fileName));
    QCOMPARE(image.size(), expectedSize);

    // Not blank: more than one colour, and the blue curve is there.
    QSet<QRgb> colours;
    int bluePixels = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QRgb px = image.pixel(x, y);
            colours.insert(px);
            if (qBlue(px) > 200 && qRed(px) < 80 && qGreen(px) < 80)
                ++bluePixels;
        }
    }
    QVERIFY2(colours.size() > 1,
             qPrintable(QStringLiteral("image has %1 colour(s)").arg(colours.size())));
    QVERIFY2(bluePixels > 100,
             qPrintable(QStringLiteral("only %1 curve-coloured pixels").arg(bluePixels)));
}

QTEST_MAIN(TstQwtSmoke)
#include "tst_qwtsmoke.moc"
