#pragma once
/// Renders a painter function to a PNG or SVG file, for the CLI's report plots and snapshots.
/// Files are written to path + ".tmp" and renamed, so a reader never sees half a file.
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>
#include <functional>

namespace automode::views {

using PaintFunction = std::function<void(QPainter&, QRectF)>;

/// PNG of `size` pixels on a white background; false with a message naming the path on failure.
bool render_png(const QString& path, QSize size, const PaintFunction& paint, QString* error = nullptr);
/// SVG of `size` (user units = pixels); `title` goes into the file's <title>.
bool render_svg(const QString& path, QSize size, const PaintFunction& paint, QString* error = nullptr,
                const QString& title = {});
/// `base`.svg and `base`.png of the same painting (the report plots' pair).
bool render_svg_and_png(const QString& base, QSize size, const PaintFunction& paint, QString* error = nullptr,
                        const QString& title = {});

}  // namespace automode::views
