// Export of any view to PNG, SVG or PDF: one code path for the File menu, the clipboard, the
// headless command line (stickslip-explorer --export) and the tests.
//
// Contract
// - The format is chosen by the file name's suffix, case-insensitively: .png, .svg, .pdf
//   (supportedExportSuffixes()). Anything else fails with a message naming the suffix.
// - PNG: exactly sizePx pixels, the resolution (dots per metre) set from `dpi`, which also sets
//   the size of text and lines in pixels (a 12 pt label is 12/72 * dpi pixels high).
//   SVG and PDF: the same picture as the PNG would be, at sizePx / dpi inches (SVG view box
//   sizePx, PDF page sizePx / dpi * 25.4 mm, no margins).
// - Nothing partial is left behind: the picture is rendered into memory, then written by the one
//   all-or-nothing writer (ui/persist/file_writer.h: a temporary file beside the target, every
//   write checked, renamed over it only when complete; a device or FIFO written in place, never
//   replaced). On failure the function returns false, sets *error (when given) to one sentence
//   naming the file and the reason, and the target is untouched.
// - Every view is drawn by its one paint entry, View::paint (the Qwt plots through QwtPlotRenderer
//   at the requested size, the widget on screen not resized; the 3-D view by its QPainter routine).
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

#include <functional>

class QPainter;
class QRectF;

namespace stickslip::ui {

class View;

constexpr int defaultExportDpi = 96;

// "png", "svg", "pdf" (lower case, without the dot).
QStringList supportedExportSuffixes();
// A file-dialog filter for them, e.g. "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)".
QString exportFileFilter();

bool exportView(const View& view, const QString& fileName, QSize sizePx, int dpi, QString* error);
// The same picture as a PNG export of sizePx at dpi (clipboard, tests). Null image when sizePx is
// empty.
QImage renderViewImage(const View& view, QSize sizePx, int dpi = defaultExportDpi);

// The machinery behind exportView for anything that can paint itself into a rectangle of a
// device of the given resolution.
using PaintFunction = std::function<void(QPainter* painter, const QRectF& target, int dpi)>;
bool exportPainting(const PaintFunction& paint, const QString& fileName, QSize sizePx, int dpi,
                    QString* error, const QString& title = {});
QImage renderPaintingImage(const PaintFunction& paint, QSize sizePx, int dpi = defaultExportDpi);

}  // namespace stickslip::ui
