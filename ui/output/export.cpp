#include "ui/output/export.h"

#include "ui/style/style.h"

#include "ui/persist/file_writer.h"
#include "ui/views/frame/view.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <cmath>

namespace stickslip::ui {

namespace {

constexpr int minDpi = 10;
constexpr int maxDpi = 2400;
constexpr int maxSidePx = 20000;  // a sanity bound: 20000 x 20000 RGB32 is 1.6 GB

void setError(QString* error, const QString& message) {
    if (error) *error = message;
}

enum class Format { Png, Svg, Pdf, Unknown };

Format formatOf(const QString& fileName) {
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (suffix == QLatin1String("png")) return Format::Png;
    if (suffix == QLatin1String("svg")) return Format::Svg;
    if (suffix == QLatin1String("pdf")) return Format::Pdf;
    return Format::Unknown;
}

// The theme's background (white in the light and projector themes).
void fillWhite(QPainter* painter, const QRectF& target) {
    painter->save();
    painter->setPen(Qt::NoPen);
    painter->setBrush(style::background());
    painter->drawRect(target);
    painter->restore();
}

void paintInto(QPainter* painter, const PaintFunction& paint, const QRectF& target, int dpi) {
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setRenderHint(QPainter::TextAntialiasing, true);
    painter->setRenderHint(QPainter::SmoothPixmapTransform, true);
    fillWhite(painter, target);
    paint(painter, target, dpi);
}

// Every view paints itself through its one paint entry.
PaintFunction paintFunctionFor(const View& view) {
    return [&view](QPainter* painter, const QRectF& target, int dpi) {
        view.paint(painter, target, double(dpi));
    };
}

bool checkSize(QSize sizePx, int dpi, QString* error) {
    if (sizePx.width() <= 0 || sizePx.height() <= 0 || sizePx.width() > maxSidePx ||
        sizePx.height() > maxSidePx) {
        setError(error, QStringLiteral("invalid export size %1 x %2 pixels (allowed 1 to %3)")
                            .arg(sizePx.width()).arg(sizePx.height()).arg(maxSidePx));
        return false;
    }
    if (dpi < minDpi || dpi > maxDpi) {
        setError(error, QStringLiteral("invalid export resolution %1 dpi (allowed %2 to %3)")
                            .arg(dpi).arg(minDpi).arg(maxDpi));
        return false;
    }
    return true;
}

}  // namespace

QStringList supportedExportSuffixes() {
    return {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
}

QString exportFileFilter() {
    return QStringLiteral("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
}

QImage renderPaintingImage(const PaintFunction& paint, QSize sizePx, int dpi) {
    if (sizePx.isEmpty() || dpi <= 0) return {};
    QImage image(sizePx, QImage::Format_RGB32);
    const int dotsPerMeter = int(std::lround(dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(style::background());
    QPainter painter(&image);
    paintInto(&painter, paint, QRectF(QPointF(0, 0), QSizeF(sizePx)), dpi);
    painter.end();
    return image;
}

bool exportPainting(const PaintFunction& paint, const QString& fileName, QSize sizePx, int dpi,
                    QString* error, const QString& title) {
    if (fileName.isEmpty()) {
        setError(error, QStringLiteral("no file name given for the export"));
        return false;
    }
    const Format format = formatOf(fileName);
    if (format == Format::Unknown) {
        const QString suffix = QFileInfo(fileName).suffix();
        setError(error, QStringLiteral("cannot export to '%1': unsupported file type %2 "
                                       "(use .png, .svg or .pdf)")
                            .arg(fileName,
                                 suffix.isEmpty() ? QStringLiteral("(no suffix)")
                                                  : QStringLiteral(".") + suffix));
        return false;
    }
    if (!checkSize(sizePx, dpi, error)) return false;

    // Rendered into memory first, then written all or nothing by the one writer (file_writer.h):
    // every write checked, libpng never sees the disk (no stray "libpng error" line on a full one).
    QByteArray bytes;
    QBuffer file(&bytes);
    file.open(QIODevice::WriteOnly);
    const QRectF target(QPointF(0, 0), QSizeF(sizePx));
    bool ok = true;
    switch (format) {
    case Format::Png: {
        const QImage image = renderPaintingImage(paint, sizePx, dpi);
        ok = !image.isNull() && image.save(&file, "PNG");
        break;
    }
    case Format::Svg: {
        QSvgGenerator generator;
        generator.setOutputDevice(&file);
        generator.setSize(sizePx);
        generator.setViewBox(target);
        generator.setResolution(dpi);
        generator.setTitle(title.isEmpty() ? QFileInfo(fileName).completeBaseName() : title);
        generator.setDescription(QStringLiteral("stick-slip explorer"));
        QPainter painter;
        ok = painter.begin(&generator);
        if (ok) {
            paintInto(&painter, paint, target, dpi);
            ok = painter.end();
        }
        break;
    }
    case Format::Pdf: {
        QPdfWriter writer(&file);
        writer.setResolution(dpi);
        writer.setTitle(title.isEmpty() ? QFileInfo(fileName).completeBaseName() : title);
        writer.setCreator(QStringLiteral("stick-slip explorer"));
        const QSizeF mm(sizePx.width() * 25.4 / dpi, sizePx.height() * 25.4 / dpi);
        writer.setPageSize(QPageSize(mm, QPageSize::Millimeter, QString(), QPageSize::ExactMatch));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter;
        ok = painter.begin(&writer);
        if (ok) {
            // The page in device pixels (equal to sizePx up to the rounding of the page size).
            const QRectF page(0, 0, writer.width(), writer.height());
            paintInto(&painter, paint, page, dpi);
            ok = painter.end();
        }
        break;
    }
    case Format::Unknown: break;
    }
    file.close();
    if (!ok || bytes.isEmpty()) {
        setError(error, QStringLiteral("cannot write '%1': rendering failed").arg(fileName));
        return false;
    }
    return writeFileAtomically(fileName, bytes, files::Durability::Fast, files::SpecialFiles::WriteInPlace, error);
}

bool exportView(const View& view, const QString& fileName, QSize sizePx, int dpi, QString* error) {
    return exportPainting(paintFunctionFor(view), fileName, sizePx, dpi, error, view.viewTitle());
}

QImage renderViewImage(const View& view, QSize sizePx, int dpi) {
    return renderPaintingImage(paintFunctionFor(view), sizePx, dpi);
}

}  // namespace stickslip::ui
