#pragma once
/// World metres ↔ widget pixels for the arena view, seen from above without mirroring: +x to the
/// right, +y up. The arena's square of half side `world_half_extent` is fitted into the viewport,
/// then scaled by `zoom` about the viewport centre and shifted by `pan` (pixels).
#include <QPointF>
#include <QRectF>
#include <QTransform>

namespace automode::views {

class ArenaTransform {
 public:
  static constexpr double kMinZoom = 0.25;
  static constexpr double kMaxZoom = 40.0;

  ArenaTransform() = default;
  ArenaTransform(QRectF viewport, double world_half_extent) : viewport_(viewport), half_extent_(world_half_extent) {}

  void setViewport(QRectF viewport) { viewport_ = viewport; }
  QRectF viewport() const { return viewport_; }
  /// half side (m) of the world square that fits the viewport at zoom 1; non-positive values read as 1
  void setWorldHalfExtent(double metres) { half_extent_ = metres; }
  double worldHalfExtent() const { return half_extent_ > 0 ? half_extent_ : 1.0; }

  double zoom() const { return zoom_; }
  /// clamped to [kMinZoom, kMaxZoom]
  void setZoom(double zoom);
  QPointF pan() const { return pan_; }
  void setPan(QPointF pixels) { pan_ = pixels; }
  /// zoom 1, no pan
  void reset();

  /// pixels per metre
  double scale() const;
  QPointF toPixel(QPointF world) const;
  QPointF toWorld(QPointF pixel) const;
  double toPixels(double metres) const { return metres * scale(); }
  /// the same mapping as a QTransform (world → pixels), for painting in world coordinates
  QTransform toQTransform() const;

  /// multiplies the zoom by `factor` (clamped) keeping the world point under `pixel` fixed
  void zoomAround(QPointF pixel, double factor);
  void panBy(QPointF pixel_delta) { pan_ += pixel_delta; }

  bool operator==(const ArenaTransform&) const = default;

 private:
  QPointF centre() const { return viewport_.center() + pan_; }
  QRectF viewport_;
  double half_extent_ = 1.0;
  double zoom_ = 1.0;
  QPointF pan_;
};

}  // namespace automode::views
