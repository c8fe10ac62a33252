// Every view, in every theme and at both text scales (normal and presentation), renders the same
// pixels as when the fingerprints in tests/views/export_fingerprints.txt were taken: a change of
// structure (files moved, code shared, machinery replaced) must not change a single exported pixel.
//
// A fingerprint is the SHA-256 of the picture's ARGB32 pixels, row by row. Pixels depend on the
// fonts, Qt and Qwt of the machine, so the file's first line names the stack it was taken on; on
// another stack the comparison is skipped (and says so), since there it would only measure the
// fonts. After a change that is meant to alter pictures, take new fingerprints with
//   STICKSLIP_UPDATE_FINGERPRINTS=1 tst_export_identity
// and look at the pictures that changed (they are written beside the test on a mismatch).
#include "tests/views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/style/theme.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"
#include "ui/window/analysis_controller.h"

#include "core/parameter_table.h"

#include <qwt_global.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFontInfo>
#include <QMap>
#include <QSysInfo>
#include <QTextStream>
#include <QtTest>

#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

const QSize pictureSize(720, 450);

QString fingerprintFile() { return QStringLiteral(STICKSLIP_EXPORT_FINGERPRINTS); }

// The stack the pixels depend on: Qt, Qwt, the font the views resolve to.
QString stackLine() {
    const QFontInfo font{QFont()};
    return QStringLiteral("# stack: Qt %1, Qwt %2, font %3 %4pt, %5")
        .arg(QLatin1String(qVersion()), QLatin1String(QWT_VERSION_STR), font.family())
        .arg(font.pointSize())
        .arg(QSysInfo::prettyProductName());
}

QByteArray fingerprint(const QImage& image) {
    const QImage argb = image.convertToFormat(QImage::Format_ARGB32);
    QCryptographicHash hash(QCryptographicHash::Sha256);
    for (int y = 0; y < argb.height(); ++y)
        hash.addData(QByteArrayView(reinterpret_cast<const char*>(argb.constScanLine(y)),
                                    qsizetype(argb.width()) * 4));
    return hash.result().toHex();
}

// Sweep and atlas: a small result computed to the end by their controller, so that their plots are
// drawn, not only their empty state.
void computeAnalysis(View& view) {
    AnalysisController controller;
    QVERIFY(controller.attach(&view));
    if (auto* sweep = qobject_cast<SweepView*>(&view)) {
        SweepView::Settings s;
        s.row = findSweepRow("Kp");
        s.from = 6.0;
        s.to = 40.0;
        s.points = 10;
        s.logarithmic = true;
        QVERIFY(controller.setSettings(sweep, s));
        QVERIFY(controller.runToCompletion(sweep));
    } else if (auto* atlas = qobject_cast<AtlasView*>(&view)) {
        AtlasView::Settings s;
        s.x = {findSweepRow("Kp"), 2.0, 40.0, 8, false};
        s.y = {findSweepRow("Ki"), 20.0, 300.0, 6, false};
        QVERIFY(controller.setSettings(atlas, s));
        QVERIFY(controller.runToCompletion(atlas));
    }
}

}  // namespace

class TestExportIdentity : public QObject {
    Q_OBJECT

    QMap<QString, QByteArray> taken_;

private slots:
    void initTestCase() {
        const std::pair<const char*, ScenePtr> scenes[] = {
            {"pd", testscenes::pdScene()},
            {"pid", testscenes::pidScene()},
            {"coulomb", testscenes::pidScene("table3-b2")}};
        for (const QString& themeKey : themeKeys()) {
            for (const double scale : {1.0, style::presentationScale}) {
                setCurrentTheme(*themeFromKey(themeKey));
                setCurrentTextScale(scale);
                for (const auto& [label, scene] : scenes) {
                    for (const QString& name : viewNames()) {
                        const bool analysis = name == QLatin1String("sweep") || name == QLatin1String("atlas");
                        // The analyses from the PID scene only (their own computation is the picture).
                        if (analysis && QLatin1String(label) != QLatin1String("pid")) continue;
                        std::unique_ptr<View> view(createView(name));
                        QVERIFY(view);
                        view->resize(pictureSize);
                        view->setScene(scene);
                        if (analysis) computeAnalysis(*view);
                        const QImage image = renderViewImage(*view, pictureSize);
                        QVERIFY2(!image.isNull(), qPrintable(name));
                        const QString key = QStringLiteral("%1/%2/%3/%4")
                                                .arg(themeKey, scale == 1.0 ? QStringLiteral("normal")
                                                                            : QStringLiteral("presentation"),
                                                     QLatin1String(label), name);
                        taken_.insert(key, fingerprint(image));
                        images_.insert(key, image);
                    }
                }
            }
        }
        setCurrentTheme(ThemeName::Light);
        setCurrentTextScale(1.0);
    }

    void picturesAreUnchanged() {
        if (qEnvironmentVariableIntValue("STICKSLIP_UPDATE_FINGERPRINTS") == 1) {
            QFile f(fingerprintFile());
            QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text),
                     qPrintable(f.errorString()));
            QTextStream out(&f);
            out << stackLine() << "\n";
            for (auto it = taken_.cbegin(); it != taken_.cend(); ++it) out << it.key() << " " << it.value() << "\n";
            out.flush();
            QVERIFY2(out.status() == QTextStream::Ok && f.flush(), "the fingerprints could not be written");
            QSKIP("fingerprints taken anew (STICKSLIP_UPDATE_FINGERPRINTS=1); nothing compared");
        }
        QFile f(fingerprintFile());
        QVERIFY2(f.open(QIODevice::ReadOnly | QIODevice::Text),
                 qPrintable(QStringLiteral("%1: %2").arg(fingerprintFile(), f.errorString())));
        QTextStream in(&f);
        const QString stack = in.readLine();
        if (stack != stackLine())
            QSKIP(qPrintable(QStringLiteral("the fingerprints are of another stack (%1); this machine: %2")
                                 .arg(stack.mid(2), stackLine().mid(2))));
        QMap<QString, QByteArray> expected;
        while (!in.atEnd()) {
            const QStringList parts = in.readLine().split(QLatin1Char(' '), Qt::SkipEmptyParts);
            if (parts.size() == 2) expected.insert(parts[0], parts[1].toLatin1());
        }
        QStringList changed, missing, extra;
        for (auto it = expected.cbegin(); it != expected.cend(); ++it) {
            if (!taken_.contains(it.key())) missing << it.key();
            else if (taken_.value(it.key()) != it.value()) changed << it.key();
        }
        for (auto it = taken_.cbegin(); it != taken_.cend(); ++it)
            if (!expected.contains(it.key())) extra << it.key();
        const QDir out(QDir::currentPath());
        for (const QString& key : changed)
            images_.value(key).save(out.filePath(QStringLiteral("changed-%1.png").arg(QString(key).replace(QLatin1Char('/'), QLatin1Char('-')))));
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("pictures no longer rendered: ") + missing.join(QStringLiteral(", "))));
        QVERIFY2(extra.isEmpty(), qPrintable(QStringLiteral("pictures without a fingerprint: ") + extra.join(QStringLiteral(", "))));
        QVERIFY2(changed.isEmpty(),
                 qPrintable(QStringLiteral("%1 of %2 pictures changed (written as changed-*.png in %3): %4")
                                .arg(changed.size())
                                .arg(expected.size())
                                .arg(out.path(), changed.join(QStringLiteral(", ")))));
    }

private:
    QMap<QString, QImage> images_;
};

QTEST_MAIN(TestExportIdentity)
#include "tst_export_identity.moc"
