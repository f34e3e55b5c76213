#include "views/offscreen_render.h"

#include <QFile>
#include <QImage>
#include <QSvgGenerator>
#include <cstdio>

namespace automode::views {

namespace {

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

bool valid_size(const QString& path, QSize size, QString* error) {
  if (size.width() < 1 || size.height() < 1 || size.width() > 20000 || size.height() > 20000)
    return fail(error, path + QStringLiteral(": image size %1x%2 is outside 1..20000").arg(size.width()).arg(size.height()));
  return true;
}

// std::rename replaces an existing target atomically on POSIX (QFile::rename refuses to)
bool commit(const QString& tmp, const QString& path, QString* error) {
  if (std::rename(QFile::encodeName(tmp).constData(), QFile::encodeName(path).constData()) != 0) {
    QFile::remove(tmp);
    return fail(error, path + QStringLiteral(": cannot replace the file"));
  }
  return true;
}

}  // namespace

bool render_png(const QString& path, QSize size, const PaintFunction& paint, QString* error) {
  if (!valid_size(path, size, error)) return false;
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  if (image.isNull()) return fail(error, path + QStringLiteral(": cannot allocate the image"));
  image.fill(Qt::white);
  {
    QPainter p(&image);
    if (paint) paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  const QString tmp = path + QStringLiteral(".tmp");
  if (!image.save(tmp, "PNG")) {
    QFile::remove(tmp);
    return fail(error, path + QStringLiteral(": cannot write ") + tmp);
  }
  return commit(tmp, path, error);
}

bool render_svg(const QString& path, QSize size, const PaintFunction& paint, QString* error, const QString& title) {
  if (!valid_size(path, size, error)) return false;
  const QString tmp = path + QStringLiteral(".tmp");
  {
    QFile probe(tmp);
    if (!probe.open(QIODevice::WriteOnly)) return fail(error, path + QStringLiteral(": cannot write ") + tmp);
  }
  QSvgGenerator svg;
  svg.setFileName(tmp);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  if (!title.isEmpty()) svg.setTitle(title);
  {
    QPainter p;
    if (!p.begin(&svg)) {
      QFile::remove(tmp);
      return fail(error, path + QStringLiteral(": cannot start the SVG painter"));
    }
    p.fillRect(QRectF(QPointF(0, 0), QSizeF(size)), Qt::white);
    if (paint) paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  return commit(tmp, path, error);
}

bool render_svg_and_png(const QString& base, QSize size, const PaintFunction& paint, QString* error,
                        const QString& title) {
  return render_svg(base + QStringLiteral(".svg"), size, paint, error, title) &&
         render_png(base + QStringLiteral(".png"), size, paint, error);
}

}  // namespace automode::views
