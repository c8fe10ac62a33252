// The paper's figures (ui/output/figures.h): each has content beyond its frame, an export writes every
// file valid in every format with its caption and tables.md, and a folder that cannot be written
// is refused before anything is computed.
#include "figure_tolerances.h"

#include "ui/output/figures.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdlib>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// The share of pixels of two images of one size that differ by more than the tolerance.
double differingShare(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    if (x.size() != y.size() || x.isNull()) return -1.0;
    long differing = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col)
            if (std::abs(qRed(p[col]) - qRed(q[col])) > test::pixelChannelTolerance ||
                std::abs(qGreen(p[col]) - qGreen(q[col])) > test::pixelChannelTolerance ||
                std::abs(qBlue(p[col]) - qBlue(q[col])) > test::pixelChannelTolerance)
                ++differing;
    }
    return double(differing) / (double(x.width()) * x.height());
}

}  // namespace

class TestFigures : public QObject {
    Q_OBJECT
    PaperFigureData data_;

private slots:
    void initTestCase() {
        data_ = computePaperFigureData();
        QCOMPARE(int(data_.cases.size()), 9);  // three columns in each of Tables 3, 4, 5
    }

    void contentBeyondFrame_data() {
        QTest::addColumn<QString>("name");
        for (const QString& n : paperFigureNames()) QTest::newRow(qPrintable(n)) << n;
    }
    // Every figure differs from its frame-only render (same title, axes, legend, grid) by its data;
    // the frame itself is not blank either.
    void contentBeyondFrame() {
        QFETCH(QString, name);
        const std::unique_ptr<PaperFigure> figure = makePaperFigure(name, data_);
        QVERIFY2(figure, qPrintable(QStringLiteral("figure %1 was not built").arg(name)));
        QCOMPARE(figure->name(), name);
        const QImage full = renderPaintingImage(figure->painting(FigureContent::Full), paperFigureSize());
        const QImage frame = renderPaintingImage(figure->painting(FigureContent::FrameOnly), paperFigureSize());
        QImage white(paperFigureSize(), QImage::Format_RGB32);
        white.fill(Qt::white);
        QVERIFY2(differingShare(frame, white) > test::figureMinContentShare,
                 qPrintable(QStringLiteral("%1: the frame (axes, title) should be drawn").arg(name)));
        const double share = differingShare(full, frame);
        QVERIFY2(share > test::figureMinContentShare,
                 qPrintable(QStringLiteral("%1: expected more than %2 of the pixels to differ from the "
                                           "frame-only render, got %3")
                                .arg(name).arg(test::figureMinContentShare).arg(share)));
        // The caption states the parameters in the paper's symbols.
        const QString caption = figure->caption();
        for (const char* symbol : {"F_s = ", "F_k = ", "b = ", "K_p = "})
            QVERIFY2(caption.contains(QLatin1String(symbol)),
                     qPrintable(QStringLiteral("%1: caption should state %2: %3").arg(name, QLatin1String(symbol), caption)));
    }

    // The maps of figs. 7-9 carry the three parameter sets of their table, each with a fixed point.
    void mapsHaveTheirTables() {
        for (int table : {3, 4, 5}) {
            int n = 0;
            for (const RecomputedCase& c : data_.cases)
                if (c.paper.table == table) {
                    ++n;
                    QVERIFY2(c.karnopp.fit.valid, qPrintable(QString::fromStdString(c.paper.id) + ": fit expected"));
                }
            QCOMPARE(n, 3);
        }
        QVERIFY(makePaperFigure(QStringLiteral("fig99-nothing"), data_) == nullptr);
    }

    // The pictures write the notation as the views do (typeset subscripts, never a raw "x_{i+1}"
    // or "F_s", no "->", the law's name as the views spell it); the captions use the parameter
    // table's plain symbols with no ASCII stand-ins for symbols. Fig. 7's legend and caption say
    // that the fits' fixed points of the Coulomb law are step noise, not cycles; Figs. 8 and 9
    // call theirs cycles.
    void figuresWriteTheViewsNotation() {
        QTemporaryDir tmp;
        const QRegularExpression raw(QStringLiteral("[A-Za-z]_[A-Za-z0-9{]|->|<=|\\+/-|\\bcoulomb\\b|\\^"));
        const QRegularExpression rawCaption(
            QStringLiteral("->|<=|>=|\\+/-|\\balpha\\b|\\bS[12]\\b|\\ba[0-2]\\b|\\^|\\bm s\\b|\\bN s/m"));
        for (const QString& name : paperFigureNames()) {
            const std::unique_ptr<PaperFigure> figure = makePaperFigure(name, data_);
            QVERIFY(figure);
            const QRegularExpressionMatch c = rawCaption.match(figure->caption());
            QVERIFY2(!c.hasMatch(), qPrintable(QStringLiteral("%1's caption: '%2' in %3").arg(name, c.captured(), figure->caption())));
            const QString file = tmp.filePath(name + QStringLiteral(".svg"));
            QString error;
            QVERIFY2(exportPainting(figure->painting(), file, paperFigureSize(), 96, &error, name), qPrintable(error));
            QFile svg(file);
            QVERIFY(svg.open(QIODevice::ReadOnly));
            // The texts drawn: the contents of the SVG's <text> elements.
            QStringList texts;
            const QRegularExpression element(QStringLiteral("<text[^>]*>([^<]*)</text>"));
            for (auto it = element.globalMatch(QString::fromUtf8(svg.readAll())); it.hasNext();)
                texts << it.next().captured(1);
            const QString drawn = texts.join(QLatin1Char('\n'));
            QVERIFY2(!texts.isEmpty(), qPrintable(name + QStringLiteral(": no text drawn")));
            // The painted views (Figs. 1, 2) keep their own plain labels; the plots are checked.
            if (!name.startsWith(QLatin1String("fig3")) && !name.startsWith(QLatin1String("fig7")) &&
                !name.startsWith(QLatin1String("fig8")) && !name.startsWith(QLatin1String("fig9")))
                continue;
            const QRegularExpressionMatch m = raw.match(drawn);
            QVERIFY2(!m.hasMatch(), qPrintable(QStringLiteral("%1 draws '%2' in: %3").arg(name, m.captured(), drawn)));
            if (name.startsWith(QLatin1String("fig7"))) {
                QCOMPARE(drawn.count(QStringLiteral("step noise")), 3);
                QVERIFY2(!drawn.contains(QStringLiteral("cycle, x")), qPrintable(drawn));
                QCOMPARE(figure->caption().count(QStringLiteral("step noise")), 3);
                QVERIFY(drawn.contains(QStringLiteral("Coulomb")));
            } else if (!name.startsWith(QLatin1String("fig3"))) {
                QCOMPARE(drawn.count(QStringLiteral("cycle, x = ")), 3);
                QVERIFY(!drawn.contains(QStringLiteral("step noise")));
            }
        }
    }

    void tablesMarkdown() {
        const QString md = paperTablesMarkdown(data_);
        for (const char* heading : {"## Table 1", "## Table 3", "## Table 4", "## Table 5"})
            QVERIFY2(md.contains(QLatin1String(heading)), heading);
        // Each of the nine columns appears as paper, Karnopp band and ideal rows.
        QCOMPARE(md.count(QRegularExpression(QStringLiteral("\\| paper \\| -?[0-9]"))), 9);
        QCOMPARE(md.count(QStringLiteral("| Karnopp band |")), 9);
        QCOMPARE(md.count(QStringLiteral("| ideal |")), 9);
    }

    // One export in every format into a folder that does not exist yet.
    void exportWritesEveryFile() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath(QStringLiteral("new/figures"));
        QString error;
        QStringList written;
        const QSize size(800, 600);
        QVERIFY2(exportPaperFigures(dir, {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")},
                                    size, 96, &error, &written),
                 qPrintable(error));
        QCOMPARE(written.size(), paperFigureNames().size() * 4 + 1);
        for (const QString& name : paperFigureNames()) {
            const QString base = QDir(dir).filePath(name);
            const QImage png(base + QStringLiteral(".png"));
            QCOMPARE(png.size(), size);
            const std::unique_ptr<PaperFigure> figure = makePaperFigure(name, data_);
            const QImage frame = renderPaintingImage(figure->painting(FigureContent::FrameOnly), size);
            QVERIFY2(differingShare(png, frame) > test::figureMinContentShare,
                     qPrintable(name + QStringLiteral(".png: expected content beyond the frame")));
            QFile svg(base + QStringLiteral(".svg"));
            QVERIFY(svg.open(QIODevice::ReadOnly));
            const QByteArray svgText = svg.readAll();
            QVERIFY2(svgText.contains("<svg") && svgText.contains("</svg>"), qPrintable(name + ".svg"));
            int shapes = 0;
            for (const char* element : {"<path", "<polyline", "<polygon", "<rect", "<line", "<ellipse"})
                shapes += int(svgText.count(element));
            QVERIFY2(shapes > 15, qPrintable(name + QStringLiteral(".svg: expected more than 15 drawn shapes, got %1").arg(shapes)));
            QFile pdf(base + QStringLiteral(".pdf"));
            QVERIFY(pdf.open(QIODevice::ReadOnly));
            const QByteArray pdfText = pdf.readAll();
            QVERIFY2(pdfText.startsWith("%PDF-") && pdfText.contains("%%EOF"), qPrintable(name + ".pdf"));
            QFile caption(base + QStringLiteral(".txt"));
            QVERIFY(caption.open(QIODevice::ReadOnly));
            QVERIFY2(caption.readAll().contains("F_s = "), qPrintable(name + QStringLiteral(".txt: parameters")));
        }
        QFile tables(QDir(dir).filePath(QStringLiteral("tables.md")));
        QVERIFY(tables.open(QIODevice::ReadOnly));
        QVERIFY(tables.readAll().contains("## Table 5"));
        QVERIFY2(QDir(dir).entryList({QStringLiteral(".write-test*")}, QDir::Files | QDir::Hidden).isEmpty(),
                 "the write probe should be removed");
    }

    void refusesWhatCannotBeWritten() {
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("a-file"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        QString error;
        QVERIFY(!preparePaperFiguresDir(file, &error));
        QVERIFY2(error.contains(QStringLiteral("not a folder")), qPrintable(error));
        QVERIFY(!preparePaperFiguresDir(file + QStringLiteral("/below"), &error));
        QVERIFY2(error.contains(QStringLiteral("cannot create")), qPrintable(error));
        QVERIFY(!exportPaperFigures(tmp.path(), {QStringLiteral("gif")}, QSize(400, 300), 96, &error));
        QVERIFY2(error.contains(QStringLiteral("gif")), qPrintable(error));
        QVERIFY(preparePaperFiguresDir(tmp.filePath(QStringLiteral("x/y")), &error));
        QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("x/y"))).isDir());
    }
};

QTEST_MAIN(TestFigures)
#include "tst_figures.moc"
