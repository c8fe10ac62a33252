#include "ui/output/animation.h"

#include "ui/scene/scene.h"
#include "ui/persist/file_writer.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include <gif_lib.h>

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace stickslip::ui {

namespace {

void setError(QString* error, const QString& message) {
    if (error) *error = message;
}

// Maps colours to the nearest palette entry (weighted RGB distance), remembering each answer.
// Not QImage::convertToFormat(Format_Indexed8, palette, flags): for a 32-bit image Qt takes the
// entry with the smallest plain sum of channel differences and ignores the dither flags, which
// turns the tints of a colour the palette lacks (the limit-cycle highlight, light or dark) into
// greys and blue-greys where this weighting keeps a purplish hue; docs/performance.md compares
// the two on exported frames.
class Quantizer {
public:
    explicit Quantizer(const QVector<QRgb>& palette) : palette_(palette) {}
    unsigned char index(QRgb c) {
        c |= 0xFF000000u;
        const auto it = cache_.constFind(c);
        if (it != cache_.constEnd()) return *it;
        int best = 0;
        long bestD = std::numeric_limits<long>::max();
        for (int i = 0; i < palette_.size(); ++i) {
            const long dr = qRed(c) - qRed(palette_[i]), dg = qGreen(c) - qGreen(palette_[i]),
                       db = qBlue(c) - qBlue(palette_[i]);
            const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
            if (d < bestD) bestD = d, best = i;
        }
        cache_.insert(c, static_cast<unsigned char>(best));
        return static_cast<unsigned char>(best);
    }

private:
    QVector<QRgb> palette_;
    QHash<QRgb, unsigned char> cache_;
};

// giflib's output: the all-or-nothing writer, every write checked (a failure makes giflib fail).
int writeToAtomicFile(GifFileType* gif, const GifByteType* data, int length) {
    auto* file = static_cast<files::AtomicFile*>(gif->UserData);
    return file->write(data, std::size_t(length)) ? length : 0;
}

// Writes indexed frames to a GIF through the one writer (ui/persist/file_writer.h).
class GifWriter {
public:
    GifWriter(files::AtomicFile* file, QSize size, const QVector<QRgb>& palette) : size_(size) {
        int err = 0;
        gif_ = EGifOpen(file, writeToAtomicFile, &err);
        if (!gif_) return;
        EGifSetGifVersion(gif_, true);
        GifColorType colours[256];
        for (int i = 0; i < 256; ++i) {
            const QRgb c = i < palette.size() ? palette[i] : qRgb(255, 255, 255);
            colours[i] = GifColorType{GifByteType(qRed(c)), GifByteType(qGreen(c)), GifByteType(qBlue(c))};
        }
        ColorMapObject* map = GifMakeMapObject(256, colours);
        ok_ = map && EGifPutScreenDesc(gif_, size.width(), size.height(), 8, 0, map) == GIF_OK;
        GifFreeMapObject(map);
        // Loop forever (the NETSCAPE2.0 application extension).
        static const char app[] = "NETSCAPE2.0";
        const GifByteType loop[3] = {1, 0, 0};
        ok_ = ok_ && EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
              EGifPutExtensionBlock(gif_, 11, app) == GIF_OK && EGifPutExtensionBlock(gif_, 3, loop) == GIF_OK &&
              EGifPutExtensionTrailer(gif_) == GIF_OK;
    }
    ~GifWriter() { close(); }

    bool ok() const { return gif_ && ok_; }

    // One frame: the pixels that differ from the previous frame's, as one rectangle (the rest is
    // kept: disposal "do not dispose").
    bool add(const std::vector<unsigned char>& pixels, int delayCs) {
        if (!ok()) return false;
        const int w = size_.width(), h = size_.height();
        int x0 = 0, y0 = 0, x1 = w - 1, y1 = h - 1;
        if (!previous_.empty()) {
            x0 = w, y0 = h, x1 = -1, y1 = -1;
            for (int y = 0; y < h; ++y) {
                const unsigned char* a = &pixels[std::size_t(y) * w];
                const unsigned char* b = &previous_[std::size_t(y) * w];
                if (std::memcmp(a, b, std::size_t(w)) == 0) continue;
                y0 = std::min(y0, y), y1 = y;
                for (int x = 0; x < w; ++x)
                    if (a[x] != b[x]) {
                        x0 = std::min(x0, x);
                        break;
                    }
                for (int x = w - 1; x >= 0; --x)
                    if (a[x] != b[x]) {
                        x1 = std::max(x1, x);
                        break;
                    }
            }
            if (x1 < 0) x0 = y0 = x1 = y1 = 0;  // unchanged: one pixel
        }
        GraphicsControlBlock gcb;
        gcb.DisposalMode = DISPOSE_DO_NOT;
        gcb.UserInputFlag = false;
        gcb.DelayTime = delayCs;
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType ext[4];
        const size_t n = EGifGCBToExtension(&gcb, ext);
        ok_ = EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, int(n), ext) == GIF_OK &&
              EGifPutImageDesc(gif_, x0, y0, x1 - x0 + 1, y1 - y0 + 1, false, nullptr) == GIF_OK;
        for (int y = y0; ok_ && y <= y1; ++y)
            ok_ = EGifPutLine(gif_, const_cast<GifPixelType*>(&pixels[std::size_t(y) * w + x0]), x1 - x0 + 1) ==
                  GIF_OK;
        previous_ = pixels;
        return ok_;
    }

    bool close() {
        if (!gif_) return false;
        int err = 0;
        const bool closed = EGifCloseFile(gif_, &err) == GIF_OK;
        gif_ = nullptr;
        return closed && ok_;
    }

private:
    GifFileType* gif_ = nullptr;
    bool ok_ = false;
    QSize size_;
    std::vector<unsigned char> previous_;
};

}  // namespace

QString checkAnimationSettings(const AnimationSettings& s) {
    if (s.fps <= 0 || s.fps > AnimationSettings::maxFps)
        return QStringLiteral("--fps must be 1 to %1 frames per second, got %2").arg(AnimationSettings::maxFps).arg(s.fps);
    if (!(s.speed >= 0.1 - 1e-12 && s.speed <= 10.0 + 1e-12))
        return QStringLiteral("--speed must be 0.1 to 10 (times real time), got %1").arg(s.speed);
    if (!std::isnan(s.duration) && !(s.duration > 0.0 && std::isfinite(s.duration)))
        return QStringLiteral("--duration must be a positive number of seconds, got %1").arg(s.duration);
    if (!std::isnan(s.duration) && s.duration * s.fps > AnimationSettings::maxFrames)
        return QStringLiteral("--duration %1 s at %2 fps is more than %3 frames")
            .arg(s.duration).arg(s.fps).arg(AnimationSettings::maxFrames);
    if (s.size.width() < 16 || s.size.height() < 16 || s.size.width() > 4000 || s.size.height() > 4000)
        return QStringLiteral("animation size must be 16 to 4000 pixels each way, got %1x%2")
            .arg(s.size.width()).arg(s.size.height());
    if (s.dpi <= 0) return QStringLiteral("resolution must be positive, got %1 dpi").arg(s.dpi);
    return {};
}

AnimationFormat animationFormat(const QString& target, QString* error) {
    if (target.isEmpty()) {
        setError(error, QStringLiteral("no file or folder name given for the animation"));
        return AnimationFormat::Invalid;
    }
    const QFileInfo info(target);
    if (info.suffix().compare(QLatin1String("gif"), Qt::CaseInsensitive) == 0 && !info.isDir())
        return AnimationFormat::Gif;
    if (info.isDir() || target.endsWith(QLatin1Char('/')) || info.suffix().isEmpty())
        return AnimationFormat::PngFrames;
    setError(error, QStringLiteral("cannot write an animation to \"%1\": expected a .gif file or a folder for PNG frames")
                        .arg(target));
    return AnimationFormat::Invalid;
}

bool checkAnimationTarget(const QString& target, QString* error) {
    const AnimationFormat format = animationFormat(target, error);
    if (format == AnimationFormat::Invalid) return false;
    QString path = target;
    while (path.size() > 1 && path.endsWith(QLatin1Char('/'))) path.chop(1);
    const QFileInfo info(path);
    const QFileInfo parent(info.absolutePath());
    if (!parent.isDir()) {
        setError(error, QStringLiteral("cannot write \"%1\": folder \"%2\" does not exist").arg(target, info.path()));
        return false;
    }
    if (!parent.isWritable()) {
        setError(error, QStringLiteral("cannot write \"%1\": folder \"%2\" is not writable").arg(target, info.path()));
        return false;
    }
    if (format == AnimationFormat::Gif && info.exists() && !info.isWritable()) {
        setError(error, QStringLiteral("cannot write \"%1\": the file is not writable").arg(target));
        return false;
    }
    // The one writer's rule: a device or FIFO is written in place, a socket or block device refused.
    if (format == AnimationFormat::Gif && !checkWritable(target, files::SpecialFiles::WriteInPlace, error))
        return false;
    if (format == AnimationFormat::PngFrames && info.exists()) {
        if (!info.isDir()) {
            setError(error, QStringLiteral("cannot write frames to \"%1\": it is a file").arg(target));
            return false;
        }
        if (!QDir(path).isEmpty()) {
            setError(error, QStringLiteral("cannot write frames to \"%1\": the folder is not empty").arg(target));
            return false;
        }
    }
    return true;
}

QStringList animationViewNames(const QString& spec, QString* error) {
    const QStringList names = spec.split(QLatin1Char('+'), Qt::KeepEmptyParts);
    const QStringList known = viewNames();
    for (const QString& n : names)
        if (!known.contains(n)) {
            setError(error, QStringLiteral("unknown --view '%1' (expected one of %2, or two joined by +, "
                                           "e.g. mechanism+phase-xv)")
                                .arg(n, known.join(QStringLiteral(", "))));
            return {};
        }
    if (names.size() > 3) {
        setError(error, QStringLiteral("--view joins at most three views, got %1").arg(names.size()));
        return {};
    }
    return names;
}

std::vector<double> animationFrameTimes(const Scene& scene, const AnimationSettings& s) {
    const Trajectory& tr = *scene.main;
    const double t0 = tr.size() ? tr.t.front() : 0.0, t1 = tr.size() ? tr.t.back() : 0.0;
    const double start = std::isnan(s.start) ? t0 : std::clamp(s.start, t0, t1);
    const double duration = std::isnan(s.duration)
                                ? std::min((t1 - start) / s.speed, AnimationSettings::defaultMaxDuration)
                                : s.duration;
    const int frames = std::clamp(int(std::lround(duration * s.fps)), 1, AnimationSettings::maxFrames);
    std::vector<double> times(static_cast<std::size_t>(frames));
    for (int k = 0; k < frames; ++k) times[std::size_t(k)] = start + k * s.speed / s.fps;
    return times;
}

PaintFunction sideBySide(const std::vector<const View*>& views) {
    return [views](QPainter* painter, const QRectF& target, int dpi) {
        const double w = target.width() / std::max<std::size_t>(1, views.size());
        for (std::size_t i = 0; i < views.size(); ++i) {
            const QRectF cell(target.left() + i * w, target.top(), w, target.height());
            painter->save();
            views[i]->paint(painter, cell, dpi);
            painter->restore();
        }
    };
}

QVector<QRgb> animationPalette() {
    QVector<QRgb> p;
    auto add = [&p](const QColor& c) {
        const QRgb rgb = c.rgb();
        if (!p.contains(rgb)) p << rgb;
    };
    // The theme's background and ink first (white and near-black in the light theme).
    const QColor paper = style::background();
    add(paper);
    add(style::ink());
    add(Qt::white);
    add(Qt::black);
    const QColor bases[] = {style::modeColor(Mode::Stick), style::modeColor(Mode::SlipPositive),
                            style::modeColor(Mode::SlipNegative), style::stickingBandBorder(),
                            QColor(0xF0, 0xE4, 0x42), style::launchedAccent(), style::fitCurve(),
                            style::controlForce()};
    for (const QColor& c : bases) {
        add(c);
        // The tints antialiasing and translucent fills make of it on white, and darker shades.
        for (int k = 1; k < 7; ++k) add(style::mix(paper, c, k / 7.0));
        for (double d : {0.3, 0.6}) add(style::mix(c, Qt::black, d));
    }
    add(style::mix(paper, QColor(0xF0, 0xE4, 0x42), style::stickingBandFill().alphaF()));
    for (int k = 1; k < 8; ++k) add(style::mix(paper, style::ink(), k / 8.0));
    for (int g = 0; g < 40; ++g) add(QColor::fromRgb(qRgb(g * 255 / 39, g * 255 / 39, g * 255 / 39)));
    for (int r = 0; r < 5; ++r)
        for (int g = 0; g < 5; ++g)
            for (int b = 0; b < 5; ++b) {
                if (p.size() >= 256) break;
                add(QColor(r * 255 / 4, g * 255 / 4, b * 255 / 4));
            }
    while (p.size() < 256) p << qRgb(255, 255, 255);
    p.resize(256);
    return p;
}

bool exportAnimation(const std::vector<View*>& views, const Scene& scene, const AnimationSettings& settings,
                     const QString& target, QString* error, const AnimationProgress& progress, bool* cancelled) {
    if (cancelled) *cancelled = false;
    if (views.empty()) {
        setError(error, QStringLiteral("no view to animate"));
        return false;
    }
    if (const QString problem = checkAnimationSettings(settings); !problem.isEmpty()) {
        setError(error, problem);
        return false;
    }
    if (!checkAnimationTarget(target, error)) return false;
    const AnimationFormat format = animationFormat(target, error);

    const std::vector<double> times = animationFrameTimes(scene, settings);
    const int total = int(times.size());
    std::vector<const View*> painted(views.begin(), views.end());
    const PaintFunction paint = sideBySide(painted);
    const double restore = views.front()->playhead();
    auto frame = [&](int k) {
        for (View* v : views) v->setPlayhead(times[std::size_t(k)]);
        return renderPaintingImage(paint, settings.size, settings.dpi);
    };
    auto finish = [&](bool ok) {
        for (View* v : views) v->setPlayhead(restore);
        return ok;
    };
    auto cancel = [&]() {
        if (cancelled) *cancelled = true;
        setError(error, QStringLiteral("the animation export was cancelled"));
        return finish(false);
    };

    if (format == AnimationFormat::Gif) {
        // Streamed to a temporary file beside the target (removed on failure, cancel or signal).
        files::AtomicFile file;
        if (!file.open(nativePath(target), files::Durability::Fast, files::SpecialFiles::WriteInPlace)) {
            setError(error, QString::fromLocal8Bit(file.message().c_str()));
            return finish(false);
        }
        const QVector<QRgb> palette = animationPalette();
        Quantizer quantizer(palette);
        bool ok = true;
        {
            GifWriter gif(&file, settings.size, palette);
            ok = gif.ok();
            std::vector<unsigned char> pixels(std::size_t(settings.size.width()) * settings.size.height());
            for (int k = 0; ok && k < total; ++k) {
                const QImage image = frame(k).convertToFormat(QImage::Format_RGB32);
                for (int y = 0; y < image.height(); ++y) {
                    const QRgb* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
                    unsigned char* out = &pixels[std::size_t(y) * image.width()];
                    for (int x = 0; x < image.width(); ++x) out[x] = quantizer.index(row[x]);
                }
                // Delays that add up to the frame times: frame k lasts until (k + 1) / fps.
                const int delay = int(std::lround(100.0 * (k + 1) / settings.fps) - std::lround(100.0 * k / settings.fps));
                ok = gif.add(pixels, std::max(delay, 2));
                if (ok && progress && !progress(k + 1, total)) {
                    gif.close();
                    file.discard();
                    return cancel();
                }
            }
            ok = gif.close() && ok;
        }
        if (!ok || !file.commit()) {
            setError(error, file.failure() != files::Failure::None
                                ? QString::fromLocal8Bit(file.message().c_str())
                                : QStringLiteral("cannot write '%1': GIF encoding failed").arg(target));
            file.discard();
            return finish(false);
        }
        return finish(true);
    }

    // PNG frames: into a temporary folder beside the target (removed on failure, cancel or
    // signal), renamed at the end. Each frame is encoded in memory and written checked.
    QString path = target;
    while (path.size() > 1 && path.endsWith(QLatin1Char('/'))) path.chop(1);
    const QFileInfo info(path);
    files::TemporaryFolder temp;
    if (!temp.create(nativePath(info.absoluteFilePath()))) {
        setError(error, QString::fromLocal8Bit(temp.message().c_str()));
        return finish(false);
    }
    const int digits = std::max(4, int(QString::number(total).size()));
    for (int k = 0; k < total; ++k) {
        const QString name = QStringLiteral("frame-%1.png").arg(k + 1, digits, 10, QLatin1Char('0'));
        QByteArray bytes;
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        if (!frame(k).save(&buffer, "PNG")) {
            setError(error, QStringLiteral("cannot write frame %1 of '%2': PNG encoding failed").arg(k + 1).arg(target));
            return finish(false);
        }
        if (!temp.writeFile(name.toStdString(), bytes.constData(), std::size_t(bytes.size()))) {
            setError(error, QString::fromLocal8Bit(temp.message().c_str()));
            return finish(false);
        }
        if (progress && !progress(k + 1, total)) return cancel();
    }
    if (!temp.commit()) {
        setError(error, QString::fromLocal8Bit(temp.message().c_str()));
        return finish(false);
    }
    return finish(true);
}

}  // namespace stickslip::ui
